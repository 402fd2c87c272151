// The editor program: options from the command line, the window, the main loop.
#pragma once
#include <string>
#include <vector>

namespace editor {

struct AppOptions {
    std::string scene = "cornell";
    std::string script;            // --script FILE: replay UI actions, then exit
    std::string frame_log;         // --frame-log FILE: JSON line per rendered frame
    std::vector<std::string> settings;   // --set key=value (applied to the scene's settings, so they are saved)
    bool validation = false;       // --validation: Khronos validation layer; any message makes the exit code 1
    bool sync_validation = false;  // --sync-validation: also synchronization validation
    int progressive = 8;           // --progressive N: frames of refinement after a change
    int width = 1152, height = 648;
    int view_w = 544, view_h = 408;      // --viewport WxH: the rendered frame's size (tests use smaller, faster ones)
};

// Parses argv; returns false (and prints the reason or the usage) when the program should exit with `code`.
bool parse_options(int argc, char** argv, AppOptions& out, int& code);

// Runs the editor; returns the process exit code.
int run_app(const AppOptions& options);

}  // namespace editor
