// gridlight: renders scenes with global illumination from many lights (Lighting Grid Hierarchy).
#include <cstdio>
#include <cstring>
#include <string>

#include "runtime/cli/commands.h"
#include "runtime/process.h"
#include "runtime/settings.h"

namespace {

struct Command {
    const char* name;
    int (*fn)(int, char**);
    const char* help;
};

const Command k_commands[] = {
    {"render", cli::cmd_render, "render a scene to PREFIX.exr + PREFIX.png (the default command)"},
    {"plan", cli::cmd_plan, "print the compiled frame graph of each frame"},
    {"compare", cli::cmd_compare, "compare two images: rmse, relmse, max abs difference, FLIP"},
    {"golden", cli::cmd_golden, "golden-image frame tests: render the cases, compare with the goldens (--update)"},
    {"bench", cli::cmd_bench, "run a benchmark and print its figures as JSON"},
    {"report", cli::cmd_report, "error against run time over a sweep of configurations (CSV, JSON, plots)"},
};

void print_usage(FILE* f) {
    std::fprintf(f, "usage: gridlight COMMAND [OPTIONS]   (gridlight COMMAND --help for its options)\n\ncommands:\n");
    for (const Command& c : k_commands) std::fprintf(f, "  %-10s %s\n", c.name, c.help);
    std::fprintf(f, "\n  --help-settings  the table of render settings (--set key=value)\n");
}

}  // namespace

int main(int argc, char** argv) {
    rt::tune_process_for_vulkan();
    if (argc < 2) {
        print_usage(stderr);
        return 2;
    }
    const std::string cmd = argv[1];
    if (cmd == "--help" || cmd == "-h" || cmd == "help") {
        print_usage(stdout);
        return 0;
    }
    if (cmd == "--help-settings") {
        std::fputs(rt::settings_help().c_str(), stdout);
        return 0;
    }
    for (const Command& c : k_commands)
        if (cmd == c.name) return c.fn(argc, argv);
    std::fprintf(stderr, "gridlight: usage error: unknown command '%s' (gridlight --help lists the commands)\n", cmd.c_str());
    return 2;
}
