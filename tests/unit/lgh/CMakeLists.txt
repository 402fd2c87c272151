gridlight_add_test(lgh_tests
  SOURCES lgh_math_test.cpp lgh_emission_test.cpp lgh_mirror_test.cpp lgh_update_test.cpp lgh_check.cpp
  LIBS gridlight::gpu_test_support
  LABELS "unit")
gridlight_add_test(lgh_gpu_tests
  SOURCES lgh_gpu_test.cpp lgh_degenerate_test.cpp lgh_check.cpp
  LIBS gridlight::gpu_test_support
  LABELS "unit;gpu"
  TIMEOUT 900)
gridlight_add_test(lgh_large_tests
  SOURCES lgh_large_test.cpp lgh_check.cpp
  LIBS gridlight::gpu_test_support
  LABELS "unit;gpu")
gridlight_add_test(lgh_update_gpu_tests
  SOURCES lgh_update_gpu_test.cpp lgh_check.cpp
  LIBS gridlight::gpu_test_support
  LABELS "unit;gpu")
