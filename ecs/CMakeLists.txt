# gridlight::ecs — entities, sparse-set storages, views, signals, change versions, schedule phases,
# and the plain-struct components (ecs/components/). No rendering knowledge, no dependency on
# render/ or runtime/. Mostly header-only templates; the .cpp files hold the non-template parts.
add_library(gridlight_ecs STATIC
  assert.cpp
  schedule.cpp
  type_index.cpp)
add_library(gridlight::ecs ALIAS gridlight_ecs)

# Users include "ecs/registry.h", "ecs/components/transform.h", ... (installed under include/gridlight/ecs).
target_include_directories(gridlight_ecs PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>
                                                $<INSTALL_INTERFACE:include/gridlight>)
# GLM's conventions are part of every header's meaning (radians; Vulkan's [0, 1] depth in glm::perspective):
# whoever includes them, inside the build or through the installed package, compiles them the same way.
target_compile_definitions(gridlight_ecs PUBLIC GLM_FORCE_RADIANS GLM_FORCE_DEPTH_ZERO_TO_ONE)
target_compile_features(gridlight_ecs PUBLIC cxx_std_20)
target_link_libraries(gridlight_ecs
  PUBLIC glm::glm
  PRIVATE gridlight::options)
