// gridlight render: renders a scene (built-in name, .json scene file, .gltf/.glb) for N frames of its
// animation and writes the last frame (or every frame) as PREFIX.exr (linear) + PREFIX.png (tone-mapped).
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "render/cpu/path_tracer.h"
#include "runtime/cli/args.h"
#include "runtime/cli/commands.h"
#include "runtime/cli/frame_loop.h"
#include "runtime/cli/output_paths.h"
#include "runtime/cli/stats_json.h"
#include "runtime/image.h"
#include "runtime/log.h"

namespace cli {
namespace {

const std::vector<OptionSpec> k_options = {
    {"scene", "NAME|FILE", "built-in scene (cornell, furnace, sphere-on-plane, arena, terrain) or a .json/.gltf/.glb file (default cornell)"},
    {"out", "PREFIX", "output prefix (default out/<scene>): writes PREFIX.exr and PREFIX.png"},
    {"size", "WxH", "image size (default 512x512)"},
    {"backend", "gpu|cpu", "the GPU frame graph (Vulkan) or the CPU mirror (Embree) (default gpu)"},
    {"frames", "N", "render N frames of the scene's animation and write the last (default 1)"},
    {"out-every", "", "write every frame as PREFIX.NNNN.exr/.png"},
    {"set", "KEY=VALUE", "a render setting (gridlight --help-settings)", true},
    {"stats", "FILE.json", "write per-pass timings, culled passes and counters of the last frame"},
    {"export", "STAGE", "also write a stage output (e.g. gbuffer.normal, direct) as PREFIX.STAGE.exr", true},
    {"validation", "", "enable the Vulkan validation layer (messages are printed; any makes the exit code 1)"},
    {"help-settings", "", "print the settings table"},
};

std::string default_prefix(const std::string& scene) {
    std::string stem = std::filesystem::path(scene).stem().string();
    return "out/" + (stem.empty() ? std::string("render") : stem);
}

rt::Status write_frame(const render::FrameOutputs& out, const std::string& prefix, Backend backend, float exposure) {
    std::error_code ec;
    std::filesystem::path parent = std::filesystem::path(prefix).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent, ec);
    GL_TRY(rt::write_exr(out.final, prefix + ".exr"));
    auto ldr = out.images.find("final.ldr");
    if (backend == Backend::gpu && ldr != out.images.end()) return rt::write_png_display(ldr->second, prefix + ".png");
    return rt::write_png(out.final, prefix + ".png", exposure);
}

}  // namespace

int cmd_render(int argc, char** argv) {
    auto args = parse_args("render", k_options, argc, argv, 2);
    if (!args) return ErrorExit::report("render", args.error().message.c_str(), args.error().exit_code);
    if (args->has("help")) {
        std::fputs(usage_text("gridlight render", "[--scene NAME|FILE] [--out PREFIX] [--size WxH] [--backend gpu|cpu] "
                                                  "[--frames N] [--set key=value]... [--stats FILE.json]",
                              k_options).c_str(),
                   stdout);
        return 0;
    }
    if (args->has("help-settings")) {
        std::fputs(rt::settings_help().c_str(), stdout);
        return 0;
    }
    if (!args->positionals().empty())
        return ErrorExit::report("render", rt::str("unexpected argument '", args->positionals()[0], "'").c_str(), 2);

    FrameLoopOptions opt;
    opt.scene = args->get("scene", "cornell");
    auto size = args->size("size", 512, 512);
    if (!size) return ErrorExit::report("render", size.error().message.c_str(), 2);
    opt.width = size->first;
    opt.height = size->second;
    const std::string backend = args->get("backend", "gpu");
    if (backend != "gpu" && backend != "cpu")
        return ErrorExit::report("render", rt::str("--backend '", backend, "': expected gpu or cpu").c_str(), 2);
    opt.backend = backend == "gpu" ? Backend::gpu : Backend::cpu;
    auto frames = args->integer("frames", 1, 1, 1000000);
    if (!frames) return ErrorExit::report("render", frames.error().message.c_str(), 2);
    opt.frames = static_cast<int>(*frames);
    for (const std::string& kv : args->all("set"))
        if (auto st = opt.settings.set_assignment(kv); !st) return ErrorExit::report("render", st.error().message.c_str(), 2);
    opt.validation = args->has("validation");
    const std::string prefix = args->get("out", default_prefix(opt.scene));
    const bool every = args->has("out-every");
    // Bad output paths fail before anything is rendered or written (no partial output, DESIGN.md §10).
    for (const char* ext : {".exr", ".png"})
        if (auto st = check_output_file("--out", prefix + ext, true); !st)
            return ErrorExit::report("render", st.error().message.c_str(), 1);
    if (args->has("stats"))
        if (auto st = check_output_file("--stats", args->get("stats"), false); !st)
            return ErrorExit::report("render", st.error().message.c_str(), 1);

    auto loop = FrameLoop::create(opt);
    if (!loop) return ErrorExit::report("render", loop.error().message.c_str(), loop.error().exit_code);
    render::FrameRequest request;
    request.exports = args->all("export");
    request.progress = true;
    request.stats = args->has("stats");
    request.reference_cache = render::cpu::default_cache_dir();
    if (opt.backend == Backend::gpu) request.exports.push_back("final.ldr");
    const float exposure = static_cast<float>((*loop)->scene().settings.real("exposure"));

    render::FrameOutputs out;
    for (int f = 0; f < opt.frames; ++f) {
        auto r = (*loop)->render_frame(static_cast<uint64_t>(f), request);
        if (!r) return ErrorExit::report("render", r.error().message.c_str(), r.error().exit_code);
        out = std::move(*r);
        if (every) {
            char suffix[32];
            std::snprintf(suffix, sizeof suffix, ".%04d", f);
            if (auto st = write_frame(out, prefix + suffix, opt.backend, exposure); !st)
                return ErrorExit::report("render", st.error().message.c_str(), 1);
        }
    }
    if (auto st = write_frame(out, prefix, opt.backend, exposure); !st)
        return ErrorExit::report("render", st.error().message.c_str(), 1);
    for (const std::string& stage : args->all("export")) {
        auto it = out.images.find(stage);
        if (it == out.images.end()) continue;
        if (auto st = rt::write_exr(it->second, prefix + "." + stage + ".exr"); !st)
            return ErrorExit::report("render", st.error().message.c_str(), 1);
    }
    if (args->has("stats"))
        if (auto st = write_stats_json(out, (*loop)->device_description(), opt.frames, args->get("stats")); !st)
            return ErrorExit::report("render", st.error().message.c_str(), 1);
    rt::log_info("wrote ", prefix, ".exr and ", prefix, ".png (", opt.width, "x", opt.height, ", ", opt.frames,
                 " frame(s), ", (*loop)->device_description(), ")");
    if ((*loop)->validation_messages() > 0) {
        rt::log_error("the validation layer reported ", (*loop)->validation_messages(), " message(s)");
        return 1;
    }
    return 0;
}

}  // namespace cli
