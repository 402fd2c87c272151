# Statistical tests of the sampling code: histograms against pdfs (χ²), unbiasedness; fixed seeds.
gridlight_add_test(stats_tests
  SOURCES vpl_emission_test.cpp shadow_selection_test.cpp chi_square.cpp
  LIBS gridlight::render
  LABELS "stats")
