gridlight_add_test(shadow_mirror_tests
  SOURCES shadow_mirror_test.cpp
  LIBS gridlight::gpu_test_support gridlight::render_test_support
  LABELS "mirror;gpu;lgh")
