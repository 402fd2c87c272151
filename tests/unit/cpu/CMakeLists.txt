gridlight_add_test(cpu_reference_tests
  SOURCES path_tracer_test.cpp nonfinite_scan_test.cpp bias_compensation_test.cpp
  LIBS gridlight::render_test_support
  LABELS "unit;cpu")
