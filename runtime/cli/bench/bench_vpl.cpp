// `gridlight bench vpl`: VPL generation time on cornell for about 1K, 10K, 100K and 1M VPLs (issue L1), from the
// frame graph's per-pass times of vpl-generate + vpl-compact. vpl.count sets the slots (paths x 3 bounces);
// cornell fills about 62 % of them, so the bench asks for target / 0.62 and reports the VPLs it got. Each
// repetition uses a new seed, so the VPLs are regenerated; medians of --reps runs after a warm-up.
#include <cmath>

#include "render/gpu_renderer.h"
#include "render/snapshot/extract.h"
#include "render/vk/context.h"
#include "runtime/cli/bench/bench.h"
#include "runtime/cli/frame_figures.h"
#include "runtime/scene/builtin_scenes.h"

namespace {

rt::Status bench_vpl(const cli::BenchArgs& args, cli::BenchReport& report) {
    GL_TRY_ASSIGN(auto ctx, render::vk::Context::create({}));
    report.device = ctx->info().describe();
    GL_TRY_ASSIGN(auto renderer, render::GpuRenderer::create(*ctx));
    GL_TRY_ASSIGN(rt::Scene scene, rt::make_builtin_scene("cornell"));
    std::vector<double> targets = {1e3, 1e4, 1e5, 1e6};
    if (args.quick) targets = {1e3, 1e4};
    std::vector<std::pair<double, double>> results;  // (VPLs, ms)
    uint32_t seed = 1;
    for (double target : targets) {
        std::vector<double> times;
        double vpls = 0, paths_ms = 0;
        for (int rep = 0; rep <= args.repetitions; ++rep) {
            render::Extractor ex;
            render::ExtractRequest req;
            req.width = req.height = 8;
            req.overrides = args.settings;
            GL_TRY(req.overrides.set("gi", "lgh"));
            GL_TRY(req.overrides.set("lgh.shadows", "off"));
            GL_TRY(req.overrides.set("vpl.count", cli::cornell_vpl_slots(target)));
            GL_TRY(req.overrides.set("seed", std::to_string(seed++)));
            GL_TRY_ASSIGN(render::FrameSnapshot snap, ex.extract(scene, req));
            GL_TRY_ASSIGN(render::FrameOutputs out, renderer->render(snap, {}));
            double ms = 0;
            for (const auto& p : out.passes)
                if (p.name == "vpl-generate" || p.name == "vpl-compact") ms += p.gpu_ms;
            for (const auto& p : out.passes)
                if (p.name == "vpl-generate") paths_ms = p.gpu_ms;
            vpls = out.counters["vpl.count"];
            if (rep > 0) times.push_back(ms);  // the first run warms up
        }
        const double ms = cli::median(times);
        results.push_back({vpls, ms});
        report.rows.push_back(cli::BenchRow{{"target", target}, {"vpls", vpls}, {"ms", ms}, {"trace_ms", paths_ms},
                                            {"vpls_per_s", vpls / (ms * 1e-3)}});
    }
    report.figure("ms_1k", results.front().second);
    report.figure("ms_largest", results.back().second);
    report.figure("growth_smallest_to_largest", results.back().second / results.front().second);
    report.figure("vpls_largest", results.back().first);
    report.notes.push_back("cornell, 8x8 frame, gi=lgh so that only the VPL passes consume the work; per-pass times "
                           "from the frame graph (lavapipe: host clock around one submission per pass); the paper "
                           "reports 25x growth for 1000x more VPLs on an RTX 2080");
    return {};
}

GL_REGISTER_BENCH("vpl", "VPL generation time on cornell, ~1K to ~1M VPLs (issue L1)", bench_vpl);

}  // namespace
