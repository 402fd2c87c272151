gridlight_add_test(temporal_tests
  SOURCES temporal_test.cpp
  LIBS gridlight::gpu_test_support gridlight::render_test_support
  LABELS "mirror;gpu;lgh")
