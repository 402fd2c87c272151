gridlight_add_test(runtime_tests
  SOURCES image_io_test.cpp settings_test.cpp quadrature_test.cpp
  LIBS gridlight::runtime
  LABELS "unit;runtime")
