// gridlight-editor [SCENE]: a small GLFW + Dear ImGui tool to light a scene and see every stage of its frame.
#include "editor/app.h"

int main(int argc, char** argv) {
    editor::AppOptions options;
    int code = 0;
    if (!editor::parse_options(argc, argv, options, code)) return code;
    return editor::run_app(options);
}
