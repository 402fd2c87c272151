gridlight_add_test(splat_mirror_tests
  SOURCES splat_mirror_test.cpp
  LIBS gridlight::gpu_test_support gridlight::render_test_support
  LABELS "mirror;gpu;lgh")
