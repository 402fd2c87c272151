# Issue H1: the height-field GI passes on the GPU against the CPU mirror; caching; no passes without terrain.
gridlight_add_test(heightfield_mirror_tests
  SOURCES heightfield_mirror_test.cpp
  LIBS gridlight::gpu_test_support gridlight::render_test_support
  LABELS "mirror;gpu")
