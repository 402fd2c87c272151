gridlight_add_test(memory_budget_tests
  SOURCES memory_budget_test.cpp
  LIBS gridlight::gpu_test_support gridlight::render_test_support
  LABELS "unit;gpu")
