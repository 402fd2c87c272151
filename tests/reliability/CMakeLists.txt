# Reliability (issue R1). `ctest -L reliability` runs both binaries.
# reliability_tests: determinism (the same frame twice, bit for bit, on the GPU and the CPU path; the GPU under
#   the validation layer with synchronization validation, test::GpuTest).
# reliability_long_run_tests: 1,000 animated arena frames at 64x64 under the validation layer: RSS, heap and device
#   memory flat, no validation message. Its own binary and context (no synchronization validation, see
#   long_run_test.cpp), so no other test's allocations move its RSS. The 10,000-frame run is `gridlight bench long-run`.
add_library(gridlight_reliability_support STATIC arena_sequence.cpp stage_diff.cpp)
target_link_libraries(gridlight_reliability_support PUBLIC gridlight::render PRIVATE gridlight::options)
target_include_directories(gridlight_reliability_support PUBLIC ${PROJECT_SOURCE_DIR})

gridlight_add_test(reliability_tests
  SOURCES determinism_test.cpp
  LIBS gridlight_reliability_support gridlight::gpu_test_support
  LABELS "reliability;gpu"
  TIMEOUT 600)

gridlight_add_test(reliability_long_run_tests
  SOURCES long_run_test.cpp
  LIBS gridlight_reliability_support
  LABELS "reliability;gpu;long-run"
  TIMEOUT 900)
