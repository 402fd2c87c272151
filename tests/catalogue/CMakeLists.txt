# The bad-input catalogue: cases.json run through the `gridlight` executable (catalogue_test.cpp).
gridlight_add_test(catalogue_tests
  SOURCES catalogue_test.cpp cli_process.cpp
  LIBS nlohmann_json::nlohmann_json
  LABELS "unit;cli;catalogue")
target_compile_definitions(catalogue_tests PRIVATE GRIDLIGHT_CLI="$<TARGET_FILE:gridlight>")
add_dependencies(catalogue_tests gridlight)
