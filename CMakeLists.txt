cmake_minimum_required(VERSION 3.25)
project(gridlight VERSION 0.1.0 LANGUAGES C CXX)

# gridlight: a many-light global-illumination subsystem (Lighting Grid Hierarchy) for ECS game engines.
# One library target per top-level folder: gridlight::ecs, gridlight::runtime, gridlight::shaders,
# gridlight::render; executables gridlight (CLI) and gridlight-editor.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(GRIDLIGHT_WERROR "Treat warnings in gridlight's own code as errors" OFF)
option(GRIDLIGHT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GRIDLIGHT_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; implies ASan + UBSan)" OFF)
option(GRIDLIGHT_BUILD_TESTS "Build the tests" ON)
option(GRIDLIGHT_BUILD_EDITOR "Build the editor (GLFW + Dear ImGui)" ON)
option(GRIDLIGHT_BUILD_EXAMPLES "Build the programs of examples/ (they embed gridlight through its public API)" ON)

include(cmake/Dependencies.cmake)
include(cmake/CompilerOptions.cmake)
include(cmake/Shaders.cmake)

add_subdirectory(ecs)
add_subdirectory(runtime)
add_subdirectory(shaders)
add_subdirectory(render)
add_subdirectory(runtime/cli)
if(GRIDLIGHT_BUILD_EDITOR AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/editor/CMakeLists.txt)
  add_subdirectory(editor)
endif()

if(GRIDLIGHT_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

# `cmake --install`: libraries, headers and the gridlight CMake package (find_package(gridlight)).
include(cmake/InstallGridlight.cmake)

if(GRIDLIGHT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
