# cmake -DGRIDLIGHT_BUILD_DIR=... -DGRIDLIGHT_SOURCE_DIR=... -DWORK_DIR=... -DGENERATOR=... -DCXX_COMPILER=...
#       [-DBUILD_TYPE=...] -P package_test.cmake
# 1. cmake --install the build (component dev) into WORK_DIR/prefix, a fresh folder;
# 2. configure examples/game_loop on its own against that prefix (find_package(gridlight CONFIG REQUIRED)) and
#    check it found the installed package and no path of the source tree;
# 3. build it; 4. run it for 2 frames at 32x32 and check it exits 0 with 2 timing lines of finite numbers.
cmake_minimum_required(VERSION 3.25)
foreach(v GRIDLIGHT_BUILD_DIR GRIDLIGHT_SOURCE_DIR WORK_DIR GENERATOR CXX_COMPILER)
  if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "")
    message(FATAL_ERROR "package_test.cmake: -D${v}= is required")
  endif()
endforeach()
if(NOT BUILD_TYPE)
  set(BUILD_TYPE Release)
endif()

set(prefix ${WORK_DIR}/prefix)
set(consumer ${WORK_DIR}/game_loop)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

function(step name)
  string(TIMESTAMP t0 "%s")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(TIMESTAMP t1 "%s")
  math(EXPR dt "${t1} - ${t0}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "package test: ${name} failed (exit ${rc}):\n${ARGN}\n--- stdout\n${out}\n--- stderr\n${err}")
  endif()
  message(STATUS "package test: ${name}: ok (${dt} s)")
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

step("install into ${prefix}" ${CMAKE_COMMAND} --install ${GRIDLIGHT_BUILD_DIR} --prefix ${prefix} --component dev)
if(NOT EXISTS ${prefix}/include/gridlight/render/api/gridlight.h)
  message(FATAL_ERROR "package test: the install has no include/gridlight/render/api/gridlight.h")
endif()
file(GLOB_RECURSE config_files ${prefix}/*/gridlightConfig.cmake)
if(NOT config_files)
  message(FATAL_ERROR "package test: the install has no gridlightConfig.cmake")
endif()

# Only the prefix is searched: no package registry, no system gridlight.
step("configure examples/game_loop against the prefix"
  ${CMAKE_COMMAND} -S ${GRIDLIGHT_SOURCE_DIR}/examples/game_loop -B ${consumer} -G ${GENERATOR}
    -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF)
file(STRINGS ${consumer}/CMakeCache.txt found_dir REGEX "^gridlight_DIR:")
string(FIND "${found_dir}" "${prefix}/" at)
if(NOT at GREATER -1)
  message(FATAL_ERROR "package test: find_package(gridlight) did not find the installed package: ${found_dir}")
endif()
# The consumer compiles with the installed headers only (the example's own folder aside): no include path of
# the source tree (the build folder may lie inside it, so the source folders are named one by one).
file(GLOB_RECURSE build_files ${consumer}/*.ninja ${consumer}/*flags.make)
foreach(f IN LISTS build_files)
  file(STRINGS ${f} include_lines REGEX "INCLUDES")
  foreach(line IN LISTS include_lines)
    foreach(dir ecs runtime render shaders)
      string(FIND "${line}" "${GRIDLIGHT_SOURCE_DIR}/${dir}" at)
      if(at GREATER -1)
        message(FATAL_ERROR "package test: ${f} compiles with ${GRIDLIGHT_SOURCE_DIR}/${dir}: ${line}")
      endif()
    endforeach()
    if("${line} " MATCHES " ${GRIDLIGHT_SOURCE_DIR}/? ")
      message(FATAL_ERROR "package test: ${f} compiles with the source tree ${GRIDLIGHT_SOURCE_DIR}: ${line}")
    endif()
  endforeach()
endforeach()

step("build game_loop" ${CMAKE_COMMAND} --build ${consumer})

step("run game_loop --frames 2 --size 32x32" ${consumer}/game_loop --frames 2 --size 32x32)
message(STATUS "game_loop output:\n${step_output}")
# A finite decimal as printf writes it (%.3f, %g): no nan, no inf. (CMake regexes have at most 9 groups.)
set(number "-?[0-9]+[.0-9]*[eE0-9+-]*")
string(REGEX MATCHALL "frame [0-9]+: [^\n]*" lines "${step_output}")
list(LENGTH lines n)
if(NOT n EQUAL 2)
  message(FATAL_ERROR "package test: expected 2 timing lines, got ${n}:\n${step_output}")
endif()
set(expected 0)
foreach(line IN LISTS lines)
  if(NOT line MATCHES "^frame ${expected}: cpu_ms=(${number}) gpu_ms=(${number}) passes=([0-9]+) lights=([0-9]+) mean=(${number})$")
    message(FATAL_ERROR "package test: not a timing line of finite numbers for frame ${expected}: '${line}'")
  endif()
  if(CMAKE_MATCH_3 EQUAL 0)
    message(FATAL_ERROR "package test: frame ${expected} ran no passes: '${line}'")
  endif()
  math(EXPR expected "${expected} + 1")
endforeach()
message(STATUS "package test: passed")
