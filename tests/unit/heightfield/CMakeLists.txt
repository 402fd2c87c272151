# Issue H1: height-field GI math, terrain generation, CPU mirror against analytic answers, Embree references.
gridlight_add_test(heightfield_tests
  SOURCES sh_test.cpp terrain_test.cpp heightfield_cpu_test.cpp reference_test.cpp
  LIBS gridlight::render gridlight::render_test_support OpenImageIO::OpenImageIO
  LABELS "unit")
