# The `gridlight` command line: render, plan, compare, bench, golden, report.
file(GLOB_RECURSE gl_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(gridlight ${gl_cli_sources})
target_link_libraries(gridlight PRIVATE gridlight::render gridlight::runtime gridlight::ecs gridlight::options
                                        nlohmann_json::nlohmann_json)
target_compile_definitions(gridlight PRIVATE
  GRIDLIGHT_BUILD_DESCRIPTION="${CMAKE_BUILD_TYPE} gcc ${CMAKE_CXX_COMPILER_VERSION}"
  GRIDLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
