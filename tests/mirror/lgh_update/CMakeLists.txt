gridlight_add_test(lgh_update_frame_tests
  SOURCES lgh_update_frame_test.cpp
  LIBS gridlight::gpu_test_support gridlight::render_test_support
  LABELS "mirror;gpu;lgh")
