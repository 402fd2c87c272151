// `gridlight bench shadows` (issue L4): on cornell, the shadowed LGH's pass times (lgh-splat with the shadow-sample
// selection, shadow-trace, shadow-denoise) for k = 1 and 4 at about 100K VPLs and 256x256; the whole LGH frame
// (VPLs and LGH rebuilt) against the GPU's brute-force VPL sum with visibility (gi=ir) on the same VPLs, the sum
// timed on a 64x64 frame and scaled by the pixels (its cost is linear in pixels x VPLs); and the error of the
// shadowed LGH (alpha 2, k = 1 and 4, denoised; k = 4 also with shadow.min_level 1) against that sum at about
// 10K VPLs and 128x128.
//
// Pass times from the frame graph (lavapipe: host clock around one submission per pass); medians of --reps frames
// after a warm-up. Frames that only time the shadow passes import the VPLs and the LGH.
#include <cmath>

#include "render/gpu_renderer.h"
#include "render/snapshot/extract.h"
#include "render/vk/context.h"
#include "runtime/cli/bench/bench.h"
#include "runtime/cli/frame_figures.h"
#include "runtime/metrics/image_diff.h"
#include "runtime/scene/builtin_scenes.h"

namespace {

struct Run {
    render::GpuRenderer& renderer;
    const rt::Scene& scene;
    render::Extractor extractor;
    uint64_t frame = 0;

    rt::Result<render::FrameOutputs> render(int w, int h, const rt::Settings& s, std::vector<std::string> exports = {}) {
        render::ExtractRequest req;
        req.width = w;
        req.height = h;
        req.overrides = s;
        // Every timed frame is a single-frame estimate: no temporal filter unless the settings ask for it.
        if (!s.explicit_values().count("temporal")) GL_TRY(req.overrides.set("temporal", "off"));
        req.frame = frame++;
        GL_TRY_ASSIGN(render::FrameSnapshot snap, extractor.extract(scene, req));
        render::FrameRequest fr;
        fr.exports = std::move(exports);
        return renderer.render(snap, fr);
    }
};

rt::Result<rt::Settings> settings(const rt::Settings& base, std::initializer_list<std::pair<const char*, std::string>> kv) {
    rt::Settings s = base;
    for (const auto& [k, v] : kv) GL_TRY(s.set(k, v));
    return s;
}

rt::Status bench_shadows(const cli::BenchArgs& args, cli::BenchReport& report) {
    GL_TRY_ASSIGN(auto ctx, render::vk::Context::create({}));
    report.device = ctx->info().describe();
    GL_TRY_ASSIGN(auto renderer, render::GpuRenderer::create(*ctx));
    GL_TRY_ASSIGN(rt::Scene scene, rt::make_builtin_scene("cornell"));
    Run run{*renderer, scene, {}, 0};
    const int reps = std::max(1, args.repetitions);
    const double big = args.quick ? 1e4 : 1e5;
    const int size = args.quick ? 64 : 256;
    const int ir_size = args.quick ? 16 : 64;

    // Pass times for k = 1 and 4 (the LGH imported after the first frame).
    for (const char* k : {"1", "4"}) {
        GL_TRY_ASSIGN(const rt::Settings s, settings(args.settings, {{"gi", "lgh"}, {"lgh.shadows", "on"}, {"lgh.alpha", "2"},
                                                                     {"shadow.samples", k}, {"vpl.count", cli::cornell_vpl_slots(big)}}));
        std::vector<double> splat, trace, denoise;
        for (int r = 0; r <= reps; ++r) {
            GL_TRY_ASSIGN(render::FrameOutputs o, run.render(size, size, s));
            if (r == 0) continue;
            splat.push_back(cli::pass_ms(o, "lgh-splat"));
            trace.push_back(cli::pass_ms(o, "shadow-trace"));
            denoise.push_back(cli::pass_ms(o, "shadow-denoise"));
        }
        report.rows.push_back(cli::BenchRow{{"k", std::stod(k)},
                                            {"target_vpls", big},
                                            {"size", double(size)},
                                            {"splat_select_ms", cli::median(splat)},
                                            {"trace_ms", cli::median(trace)},
                                            {"denoise_ms", cli::median(denoise)}});
        report.figure(std::string("shadow_passes_ms_k") + k,
                      cli::median(splat) + cli::median(trace) + cli::median(denoise));
    }

    // The whole LGH frame (a new seed: VPLs and LGH rebuilt) against brute force with visibility.
    std::vector<double> whole;
    double vpls = 0;
    for (int r = 0; r <= reps; ++r) {
        GL_TRY_ASSIGN(const rt::Settings s, settings(args.settings, {{"gi", "lgh"}, {"lgh.alpha", "2"}, {"shadow.samples", "4"},
                                                                     {"vpl.count", cli::cornell_vpl_slots(big)}, {"seed", std::to_string(100 + r)}}));
        GL_TRY_ASSIGN(render::FrameOutputs o, run.render(size, size, s));
        vpls = o.counters["vpl.count"];
        if (r > 0) whole.push_back(cli::frame_ms(o));
    }
    GL_TRY_ASSIGN(const rt::Settings irs, settings(args.settings, {{"gi", "ir"}, {"lgh.shadows", "on"},
                                                                   {"vpl.count", cli::cornell_vpl_slots(big)}, {"seed", "100"}}));
    GL_TRY_ASSIGN(render::FrameOutputs ir, run.render(ir_size, ir_size, irs));
    const double ir_scaled = cli::pass_ms(ir, "ir") * double(size) * size / (double(ir_size) * ir_size);
    report.figure("whole_frame_ms_100k", cli::median(whole));
    report.figure("ir_visibility_ms_100k_scaled", ir_scaled);
    report.figure("speedup_whole_frame_vs_ir_100k", ir_scaled / cli::median(whole));
    report.rows.push_back(cli::BenchRow{{"compare", std::string("whole LGH frame vs IR with visibility")},
                                        {"vpls", vpls},
                                        {"size", double(size)},
                                        {"lgh_frame_ms", cli::median(whole)},
                                        {"ir_ms_measured", cli::pass_ms(ir, "ir")},
                                        {"ir_size", double(ir_size)},
                                        {"ir_ms_scaled", ir_scaled}});

    // Error at about 10K VPLs, 128x128 (64x64 with --quick): shadowed LGH vs brute force with visibility.
    const int es = args.quick ? 32 : 128;
    // k = 1 and 4 at the settings given (shadow.min_level 2 by default), and k = 4 with every level from 1 on
    // taking part in the shadow-sample selection (shadow.min_level 1: the accurate configuration of the figure).
    GL_TRY_ASSIGN(const rt::Settings rs, settings(args.settings, {{"gi", "ir"}, {"vpl.count", cli::cornell_vpl_slots(1e4)}}));
    GL_TRY_ASSIGN(render::FrameOutputs r, run.render(es, es, rs, {"indirect"}));
    struct ErrorCase {
        const char* k;
        const char* shadow_min_level;   // nullptr: as given
        const char* figure;
    };
    for (const ErrorCase& c : {ErrorCase{"1", nullptr, "relmse_vs_ir_visibility_10k_k1"},
                               ErrorCase{"4", nullptr, "relmse_vs_ir_visibility_10k_k4"},
                               ErrorCase{"4", "1", "relmse_vs_ir_visibility_10k_k4_shadow_min_level1"}}) {
        GL_TRY_ASSIGN(rt::Settings ls, settings(args.settings, {{"gi", "lgh"}, {"lgh.alpha", "2"}, {"shadow.samples", c.k},
                                                                {"vpl.count", cli::cornell_vpl_slots(1e4)}}));
        if (c.shadow_min_level) GL_TRY(ls.set("shadow.min_level", c.shadow_min_level));
        GL_TRY_ASSIGN(render::FrameOutputs l, run.render(es, es, ls, {"indirect"}));
        GL_TRY_ASSIGN(const double e, rt::metrics::relmse(l.images.at("indirect"), r.images.at("indirect")));
        report.figure(c.figure, e);
    }
    report.notes.push_back("cornell; alpha 2; pass times from the frame graph (lavapipe: host clock around one "
                           "submission per pass), medians of --reps frames after a warm-up; the whole frame = every "
                           "pass of a frame whose VPLs and LGH are rebuilt; IR = the 'ir' pass on a smaller frame, "
                           "scaled by the pixel count");
    return {};
}

GL_REGISTER_BENCH("shadows", "shadowed LGH: pass times for k = 1, 4; whole frame vs brute force; error (issue L4)",
                  bench_shadows);

}  // namespace
