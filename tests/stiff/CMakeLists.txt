# Stiff and extreme cases (issue Q1): one named test per case, each bounded by its well-behaved twin's error.
# `ctest -L stiff` runs them; each prints a "stiff-case" line (error, yardstick, bound) for the report.
gridlight_add_test(stiff_tests
  SOURCES stiff_support.cpp stiff_vpl_test.cpp stiff_frame_test.cpp stiff_empty_scene_test.cpp stiff_open_findings_test.cpp
  LIBS gridlight::gpu_test_support gridlight::render_test_support
  LABELS "stiff;gpu"
  TIMEOUT 600)
