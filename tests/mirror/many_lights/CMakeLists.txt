gridlight_add_test(many_lights_mirror_tests
  SOURCES many_lights_mirror_test.cpp
  LIBS gridlight::gpu_test_support gridlight::render_test_support
  LABELS "mirror;gpu;lgh")
