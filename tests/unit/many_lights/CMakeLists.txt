gridlight_add_test(many_lights_tests
  SOURCES many_lights_test.cpp
  LIBS gridlight::render_test_support
  LABELS "unit;lgh")
