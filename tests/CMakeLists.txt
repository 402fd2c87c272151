# Tests: one gtest executable per area, each test registered with ctest individually.
include(GoogleTest)

set(GL_TEST_RUNTIME_DIR ${CMAKE_BINARY_DIR}/xdg-runtime)
file(MAKE_DIRECTORY ${GL_TEST_RUNTIME_DIR})
file(CHMOD ${GL_TEST_RUNTIME_DIR} DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)

# gridlight_add_test(<name> SOURCES <files...> [LIBS <targets...>] [LABELS <labels...>] [TIMEOUT <s>])
function(gridlight_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} gridlight::test_support GTest::gtest GTest::gtest_main gridlight::options)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  # gtest_discover_tests flattens list-valued PROPERTIES (two labels become a label and a bogus property), so
  # the properties are set by a script ctest runs after the discovered tests are defined; the discovery script
  # leaves their names in ${name}_TESTS.
  set(props ${CMAKE_CURRENT_BINARY_DIR}/${name}_properties.cmake)
  file(WRITE ${props}
"if(${name}_TESTS)
  set_tests_properties(\${${name}_TESTS} PROPERTIES
    LABELS \"${ARG_LABELS}\"
    TIMEOUT ${ARG_TIMEOUT}
    ENVIRONMENT \"XDG_RUNTIME_DIR=${GL_TEST_RUNTIME_DIR};GRIDLIGHT_SOURCE_DIR=${PROJECT_SOURCE_DIR}\")
endif()
")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${props})
endfunction()

add_subdirectory(support)
foreach(area unit stats mirror golden stiff fuzz catalogue editor reliability package)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
