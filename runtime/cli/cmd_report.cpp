// gridlight report error-vs-time: error against run time over a sweep of configurations (runtime/cli/report/).
#include <cstdio>
#include <filesystem>

#include "render/cpu/path_tracer.h"
#include "runtime/cli/args.h"
#include "runtime/cli/commands.h"
#include "runtime/cli/report/error_vs_time.h"

namespace cli {
namespace {

const std::vector<OptionSpec> k_options = {
    {"scene", "NAME|FILE", "built-in scene or a scene file (default cornell)"},
    {"out", "DIR", "output folder (default out/report-<scene>)"},
    {"size", "WxH", "image size (default 128x128)"},
    {"sweep", "FILE", "a JSON sweep instead of the default one (runtime/cli/report/sweep.h)"},
    {"spp", "N", "samples per pixel of the path-traced reference (default 4096)"},
    {"frames", "N", "timed frames per configuration, each with new VPLs (default 3)"},
    {"set", "KEY=VALUE", "a render setting for every configuration", true},
    {"no-plot", "", "skip the matplotlib plot"},
    {"validation", "", "enable the Vulkan validation layer (any message makes the exit code 1)"},
};

// scripts/plot_error_vs_time.py next to the source tree the binary was built from, or in the current folder.
std::string find_plot_script() {
    for (const char* p : {GRIDLIGHT_SOURCE_DIR "/scripts/plot_error_vs_time.py", "scripts/plot_error_vs_time.py"})
        if (std::filesystem::exists(p)) return p;
    return {};
}

}  // namespace

int cmd_report(int argc, char** argv) {
    auto args = parse_args("report", k_options, argc, argv, 2);
    if (!args) return ErrorExit::report("report", args.error().message.c_str(), args.error().exit_code);
    if (args->has("help") || args->positionals().empty()) {
        std::fputs(usage_text("gridlight report", "error-vs-time [--scene X] [--out DIR] [--size WxH] [--sweep FILE]",
                              k_options).c_str(), args->has("help") ? stdout : stderr);
        return args->has("help") ? 0 : 2;
    }
    if (args->positionals()[0] != "error-vs-time")
        return ErrorExit::report("report", ("unknown report '" + args->positionals()[0] + "' (error-vs-time)").c_str(), 2);
    report::ErrorVsTimeOptions o;
    o.scene = args->get("scene", "cornell");
    o.out_dir = args->get("out", "out/report-" + std::filesystem::path(o.scene).stem().string());
    auto size = args->size("size", 128, 128);
    if (!size) return ErrorExit::report("report", size.error().message.c_str(), 2);
    o.width = size->first;
    o.height = size->second;
    auto spp = args->integer("spp", 4096, 1, 1 << 20);
    if (!spp) return ErrorExit::report("report", spp.error().message.c_str(), 2);
    o.reference_spp = static_cast<uint32_t>(*spp);
    auto frames = args->integer("frames", 3, 1, 100);
    if (!frames) return ErrorExit::report("report", frames.error().message.c_str(), 2);
    o.timing_frames = static_cast<int>(*frames);
    for (const std::string& a : args->all("set"))
        if (auto st = o.base.set_assignment(a); !st) return ErrorExit::report("report", st.error().message.c_str(), 2);
    if (args->has("sweep")) {
        auto sweep = report::load_sweep(args->get("sweep"));
        if (!sweep) return ErrorExit::report("report", sweep.error().message.c_str(), 1);
        o.sweep = std::move(*sweep);
    }
    o.validation = args->has("validation");
    o.cache_dir = render::cpu::default_cache_dir();
    if (!args->has("no-plot")) {
        o.plot_script = find_plot_script();
        if (o.plot_script.empty())
            return ErrorExit::report("report", "scripts/plot_error_vs_time.py not found (or pass --no-plot)", 1);
    }
    if (auto st = report::run_error_vs_time(o); !st) return ErrorExit::report("report", st.error().message.c_str(), 1);
    return 0;
}

}  // namespace cli
