# Fuzz targets (tests/fuzz/README.md). Each target's LLVMFuzzerTestOneInput is always built into a corpus
# replayer that ctest runs over tests/fuzz/corpus/<target>/ (gcc or clang); with GRIDLIGHT_FUZZ=ON (clang only)
# the libFuzzer executables fuzz_<target> are built too, with -fsanitize=fuzzer,address,undefined.
# Only gridlight::runtime and gridlight::ecs are needed (no render/, no Vulkan).

add_library(gridlight_fuzz_io STATIC fuzz_io.cpp)
target_link_libraries(gridlight_fuzz_io PUBLIC gridlight::runtime PRIVATE gridlight::options)
target_include_directories(gridlight_fuzz_io PUBLIC ${PROJECT_SOURCE_DIR})

# The command-line parser is compiled into the gridlight executable, not a library: the target takes its source.
set(gl_fuzz_settings_cli_extra ${PROJECT_SOURCE_DIR}/runtime/cli/args.cpp)

foreach(target scene_json gltf settings_cli)
  set(extra ${gl_fuzz_${target}_extra})
  add_executable(fuzz_${target}_replay replay_main.cpp fuzz_${target}.cpp ${extra})
  target_link_libraries(fuzz_${target}_replay PRIVATE gridlight_fuzz_io gridlight::runtime gridlight::options)
  add_test(NAME fuzz.${target}.corpus
           COMMAND fuzz_${target}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  set_tests_properties(fuzz.${target}.corpus PROPERTIES LABELS "unit;fuzz" TIMEOUT 300
                       ENVIRONMENT "GRIDLIGHT_LOG=error")
  if(GRIDLIGHT_FUZZ)
    add_executable(fuzz_${target} fuzz_${target}.cpp ${extra})
    target_link_libraries(fuzz_${target} PRIVATE gridlight_fuzz_io gridlight::runtime gridlight::options)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
