# The editor driven by scripts under xvfb-run (a headless X server); needs the gridlight-editor target, and the
# `gridlight` CLI for the viewport-vs-offline-render golden.
if(TARGET gridlight-editor)
  gridlight_add_test(editor_tests
    SOURCES editor_script_test.cpp editor_interaction_test.cpp editor_kill_save_test.cpp editor_test_util.cpp
            ${PROJECT_SOURCE_DIR}/editor/state_dump.cpp
    LIBS gridlight::runtime gridlight::ecs nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO
    LABELS "editor;gpu"
    TIMEOUT 600)
  target_compile_definitions(editor_tests PRIVATE GRIDLIGHT_EDITOR="$<TARGET_FILE:gridlight-editor>"
                                                  GRIDLIGHT_CLI="$<TARGET_FILE:gridlight>")
  add_dependencies(editor_tests gridlight-editor gridlight)
endif()
