# The editor driven by a script under xvfb-run (a headless X server); needs the gridlight-editor target.
if(TARGET gridlight-editor)
  gridlight_add_test(editor_tests
    SOURCES editor_script_test.cpp
    LIBS gridlight::runtime gridlight::ecs nlohmann_json::nlohmann_json
    LABELS "editor;gpu"
    TIMEOUT 600)
  target_compile_definitions(editor_tests PRIVATE GRIDLIGHT_EDITOR="$<TARGET_FILE:gridlight-editor>")
  add_dependencies(editor_tests gridlight-editor)
endif()
