# `cmake --install <build> [--prefix P]`: the static libraries, every header they and the public API
# (render/api/) include, and a CMake package, so that an outside project does
#
#     find_package(gridlight CONFIG REQUIRED)
#     target_link_libraries(app PRIVATE gridlight::render)
#
# Components: `dev` (libraries, headers, package files) and `cli` (the `gridlight` executable).
# Layout under the prefix:
#   lib/libgridlight_{ecs,runtime,shaders,render}.a    (the shaders are embedded in libgridlight_shaders.a)
#   include/gridlight/{ecs,runtime,render}/...           #include "render/api/gridlight.h"
#   include/gridlight/shaders/shared/...                 host+device headers ("shared/camera.h")
#   lib/cmake/gridlight/gridlight{Config,ConfigVersion,Targets,Targets-<config>}.cmake
# The internal headers are installed because the public ones include some of them (rt::Scene, ecs::Registry,
# rt::Settings, render::FrameOutputs) and because render/vk/context.h is how an engine supplies its own
# Context; the installed tree mirrors the source tree so that every #include path is the same in and out.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(GRIDLIGHT_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/gridlight)
set(GRIDLIGHT_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/gridlight)

# Exported names: gridlight::ecs, gridlight::runtime, gridlight::shaders, gridlight::render. The two interface
# targets come along because the static libraries name them: shaders_headers (include path of shaders/) and
# build_options (gridlight's compile options; a consumer sees only its link options, e.g. the sanitizer
# runtime of a GRIDLIGHT_SANITIZE build, as the static libraries link it PRIVATE).
set_target_properties(gridlight_ecs PROPERTIES EXPORT_NAME ecs)
set_target_properties(gridlight_runtime PROPERTIES EXPORT_NAME runtime)
set_target_properties(gridlight_shaders PROPERTIES EXPORT_NAME shaders)
set_target_properties(gridlight_render PROPERTIES EXPORT_NAME render)
set_target_properties(gridlight_shaders_headers PROPERTIES EXPORT_NAME shaders_headers)
set_target_properties(gridlight_options PROPERTIES EXPORT_NAME build_options)

install(TARGETS gridlight_ecs gridlight_runtime gridlight_shaders gridlight_shaders_headers gridlight_render
                gridlight_options
  EXPORT gridlightTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)   # include paths: their INSTALL_INTERFACE

install(DIRECTORY ${PROJECT_SOURCE_DIR}/ecs/ DESTINATION ${GRIDLIGHT_INSTALL_INCLUDEDIR}/ecs COMPONENT dev
  FILES_MATCHING PATTERN "*.h")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/runtime/ DESTINATION ${GRIDLIGHT_INSTALL_INCLUDEDIR}/runtime COMPONENT dev
  FILES_MATCHING PATTERN "*.h" PATTERN "cli" EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/render/ DESTINATION ${GRIDLIGHT_INSTALL_INCLUDEDIR}/render COMPONENT dev
  FILES_MATCHING PATTERN "*.h")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/shaders/shared/ DESTINATION ${GRIDLIGHT_INSTALL_INCLUDEDIR}/shaders/shared
  COMPONENT dev FILES_MATCHING PATTERN "*.h")
install(FILES ${PROJECT_SOURCE_DIR}/shaders/registry.h DESTINATION ${GRIDLIGHT_INSTALL_INCLUDEDIR}/shaders
  COMPONENT dev)

install(EXPORT gridlightTargets NAMESPACE gridlight:: DESTINATION ${GRIDLIGHT_INSTALL_CMAKEDIR}
  FILE gridlightTargets.cmake COMPONENT dev)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/gridlightConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/gridlightConfig.cmake
  INSTALL_DESTINATION ${GRIDLIGHT_INSTALL_CMAKEDIR})
# 0.x: a minor version may break the API.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/gridlightConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/gridlightConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/gridlightConfigVersion.cmake
  DESTINATION ${GRIDLIGHT_INSTALL_CMAKEDIR} COMPONENT dev)

# The command line, for `gridlight render` beside an embedding engine.
install(TARGETS gridlight RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT cli)
