# The installed package, used from outside (issue 18): install this build into a fresh prefix, configure and
# build examples/game_loop there on its own with find_package(gridlight), run it for 2 frames at 32x32 and check
# its timing lines. `cmake --install` builds nothing; it copies what the build made, so this test runs after a
# full build (scripts/test.sh builds everything before ctest; the in-tree game_loop target proves the example
# compiles first). The consumer is one .cpp file.
set(gl_package_env "XDG_RUNTIME_DIR=${GL_TEST_RUNTIME_DIR}")
if(EXISTS /usr/share/vulkan/icd.d/lvp_icd.x86_64.json)
  list(APPEND gl_package_env "VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json")   # lavapipe
endif()
add_test(NAME package.find_package_game_loop
  COMMAND ${CMAKE_COMMAND}
    -DGRIDLIGHT_BUILD_DIR=${CMAKE_BINARY_DIR}
    -DGRIDLIGHT_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/package_test.cmake)
set_tests_properties(package.find_package_game_loop PROPERTIES
  LABELS package
  TIMEOUT 600
  ENVIRONMENT "${gl_package_env}")
