gridlight_add_test(interleave_mirror_tests
  SOURCES interleave_mirror_test.cpp
  LIBS gridlight::gpu_test_support gridlight::render_test_support
  LABELS "mirror;gpu;lgh")
