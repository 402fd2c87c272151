// `gridlight bench splat` (issue L3): the LGH splat's time and overdraw on cornell for about 1K, 10K, 100K and 1M
// VPLs at 256x256 and 640x360, alpha 1 and 2; and the unshadowed LGH against the unshadowed brute-force VPL sum
// (gi=ir, lgh.shadows=off) at 100K VPLs (time ratio and relmse, full frame) and 1M VPLs (time ratio; the sum
// timed on a 64x36 frame and scaled by the pixel count, its cost being linear in pixels x VPLs).
//
// Times are the frame graph's per-pass times (lavapipe: host clock around one submission per pass), medians of
// --reps frames after a warm-up; the VPLs and the LGH are built once per VPL count and imported by the timed
// frames. Overdraw comes from one extra frame with the counting pipeline (not timed).
#include <cmath>
#include <map>

#include "render/gpu_renderer.h"
#include "render/snapshot/extract.h"
#include "render/vk/context.h"
#include "runtime/cli/bench/bench.h"
#include "runtime/cli/frame_figures.h"
#include "runtime/metrics/image_diff.h"
#include "runtime/scene/builtin_scenes.h"

namespace {

struct Frame {
    render::FrameOutputs out;
    double pass_ms = 0;   // the named pass(es)
};

class Runner {
public:
    Runner(render::GpuRenderer& r, const rt::Scene& scene, const rt::Settings& base)
        : renderer_(r), scene_(scene), base_(base) {}

    // Renders one frame; sums the times of the passes whose names start with `prefix`.
    rt::Result<Frame> frame(int w, int h, const rt::Settings& s, const std::string& prefix, bool stats = false,
                            std::vector<std::string> exports = {}) {
        render::ExtractRequest req;
        req.width = w;
        req.height = h;
        req.overrides = base_;
        for (const auto& [k, v] : s.explicit_values()) GL_TRY(req.overrides.set(k, v));
        // Every timed frame is a single-frame estimate: no temporal filter unless the settings ask for it.
        if (!req.overrides.explicit_values().count("temporal")) GL_TRY(req.overrides.set("temporal", "off"));
        req.frame = frame_++;
        GL_TRY_ASSIGN(render::FrameSnapshot snap, extractor_.extract(scene_, req));
        render::FrameRequest fr;
        fr.stats = stats;
        fr.exports = std::move(exports);
        Frame f;
        GL_TRY_ASSIGN(f.out, renderer_.render(snap, fr));
        for (const auto& p : f.out.passes)
            if (p.name.rfind(prefix, 0) == 0) f.pass_ms += p.gpu_ms;
        return f;
    }

    // Median of `reps` frames' pass times after one warm-up frame.
    rt::Result<double> median_ms(int w, int h, const rt::Settings& s, const std::string& prefix, int reps) {
        std::vector<double> t;
        for (int i = 0; i <= reps; ++i) {
            GL_TRY_ASSIGN(Frame f, frame(w, h, s, prefix));
            if (i > 0) t.push_back(f.pass_ms);
        }
        return cli::median(t);
    }

private:
    render::GpuRenderer& renderer_;
    const rt::Scene& scene_;
    rt::Settings base_;
    render::Extractor extractor_;
    uint64_t frame_ = 0;
};

rt::Settings with(std::initializer_list<std::pair<const char*, std::string>> kv) {
    rt::Settings s;
    for (const auto& [k, v] : kv) (void)s.set(k, v);
    return s;
}

rt::Status bench_splat(const cli::BenchArgs& args, cli::BenchReport& report) {
    GL_TRY_ASSIGN(auto ctx, render::vk::Context::create({}));
    report.device = ctx->info().describe();
    GL_TRY_ASSIGN(auto renderer, render::GpuRenderer::create(*ctx));
    GL_TRY_ASSIGN(rt::Scene scene, rt::make_builtin_scene("cornell"));
    rt::Settings base = args.settings;
    GL_TRY(base.set("gi", "lgh"));
    GL_TRY(base.set("lgh.shadows", "off"));
    Runner run(*renderer, scene, base);

    std::vector<double> targets = {1e3, 1e4, 1e5, 1e6};
    std::vector<std::pair<int, int>> sizes = {{256, 256}, {640, 360}};
    if (args.quick) {
        targets = {1e3, 1e4};
        sizes = {{64, 64}};
    }
    const int reps = std::max(1, args.repetitions);
    // (size index, alpha) -> per target (overdraw, ms)
    std::map<std::pair<size_t, std::string>, std::vector<std::pair<double, double>>> curves;
    for (double target : targets) {
        for (size_t si = 0; si < sizes.size(); ++si) {
            const auto [w, h] = sizes[si];
            for (const std::string alpha : {"1", "2"}) {
                const rt::Settings s = with({{"vpl.count", cli::cornell_vpl_slots(target)}, {"lgh.alpha", alpha}});
                GL_TRY_ASSIGN(Frame counted, run.frame(w, h, s, "lgh-splat", true));
                GL_TRY_ASSIGN(const double ms, run.median_ms(w, h, s, "lgh-splat", reps));
                auto c = [&](const char* k) { return counted.out.counters[k]; };
                curves[{si, alpha}].push_back({c("lgh.overdraw.mean"), ms});
                report.rows.push_back(cli::BenchRow{{"target", target},
                                                    {"vpls", c("vpl.count")},
                                                    {"width", double(w)},
                                                    {"height", double(h)},
                                                    {"alpha", std::stod(alpha)},
                                                    {"lights", c("lgh.lights")},
                                                    {"levels", c("lgh.levels")},
                                                    {"splat_ms", ms},
                                                    {"overdraw_mean", c("lgh.overdraw.mean")},
                                                    {"overdraw_p95", c("lgh.overdraw.p95")},
                                                    {"overdraw_max", c("lgh.overdraw.max")},
                                                    {"rasterised_mean", c("lgh.rasterised.mean")}});
            }
        }
    }
    // The figures: cornell at 640x360 (the largest size), alpha 1, smallest to largest VPL count.
    const auto& main_curve = curves[{sizes.size() - 1, "1"}];
    report.figure("overdraw_growth", main_curve.back().first / main_curve.front().first);
    report.figure("splat_time_growth", main_curve.back().second / main_curve.front().second);
    report.figure("overdraw_mean_smallest", main_curve.front().first);
    report.figure("overdraw_mean_largest", main_curve.back().first);
    report.figure("splat_ms_smallest", main_curve.front().second);
    report.figure("splat_ms_largest", main_curve.back().second);
    const auto& a2 = curves[{sizes.size() - 1, "2"}];
    report.figure("overdraw_growth_alpha2", a2.back().first / a2.front().first);
    report.figure("splat_time_growth_alpha2", a2.back().second / a2.front().second);

    // Unshadowed LGH (alpha 2) against the unshadowed VPL sum on the same VPLs.
    const double ir_target = args.quick ? 1e4 : 1e5;
    const auto [w, h] = sizes.front();
    const rt::Settings lgh2 = with({{"vpl.count", cli::cornell_vpl_slots(ir_target)}, {"lgh.alpha", "2"}});
    rt::Settings ir = lgh2;
    GL_TRY(ir.set("gi", "ir"));
    GL_TRY_ASSIGN(Frame lf, run.frame(w, h, lgh2, "lgh-splat", false, {"indirect"}));
    GL_TRY_ASSIGN(Frame irf, run.frame(w, h, ir, "ir", false, {"indirect"}));
    GL_TRY_ASSIGN(const double lgh_ms, run.median_ms(w, h, lgh2, "lgh-splat", reps));
    const double ir_ms = irf.pass_ms;   // one frame: it is the slow one
    GL_TRY_ASSIGN(const double e, rt::metrics::relmse(lf.out.images.at("indirect"), irf.out.images.at("indirect")));
    report.figure("relmse_vs_ir_100k", e);
    report.figure("speedup_vs_ir_100k", ir_ms / lgh_ms);
    // The same with lgh.min_level = 0: the raw VPLs within level 1's support of the receiver instead of level 1's
    // grid lights, which removes the near field's aggregation error (the rest of the hierarchy is unchanged).
    rt::Settings lgh2_raw = lgh2;
    GL_TRY(lgh2_raw.set("lgh.min_level", "0"));
    GL_TRY_ASSIGN(Frame rf, run.frame(w, h, lgh2_raw, "lgh-splat", false, {"indirect"}));
    GL_TRY_ASSIGN(const double e_raw, rt::metrics::relmse(rf.out.images.at("indirect"), irf.out.images.at("indirect")));
    GL_TRY_ASSIGN(const double raw_ms, run.median_ms(w, h, lgh2_raw, "lgh-splat", reps));
    report.figure("relmse_vs_ir_100k_min_level0", e_raw);
    report.figure("speedup_vs_ir_100k_min_level0", ir_ms / raw_ms);
    report.rows.push_back(cli::BenchRow{{"compare", std::string("lgh alpha 2 vs ir, unshadowed")},
                                        {"vpls", lf.out.counters["vpl.count"]},
                                        {"width", double(w)},
                                        {"height", double(h)},
                                        {"lgh_splat_ms", lgh_ms},
                                        {"ir_ms", ir_ms},
                                        {"relmse", e}});
    if (!args.quick) {
        // 1M: LGH at 640x360 against the sum timed on 64x36 and scaled by the pixels (x100).
        const rt::Settings l1m = with({{"vpl.count", cli::cornell_vpl_slots(1e6)}, {"lgh.alpha", "1"}});
        rt::Settings i1m = l1m;
        GL_TRY(i1m.set("gi", "ir"));
        GL_TRY_ASSIGN(const double l_ms, run.median_ms(640, 360, l1m, "lgh-splat", reps));
        GL_TRY_ASSIGN(Frame small, run.frame(64, 36, i1m, "ir"));
        const double ir_scaled = small.pass_ms * (640.0 * 360.0) / (64.0 * 36.0);
        report.figure("speedup_vs_ir_1m", ir_scaled / l_ms);
        report.rows.push_back(cli::BenchRow{{"compare", std::string("lgh alpha 1 vs ir x100 pixels, 1M, 640x360")},
                                            {"vpls", small.out.counters["vpl.count"]},
                                            {"lgh_splat_ms", l_ms},
                                            {"ir_64x36_ms", small.pass_ms},
                                            {"ir_scaled_ms", ir_scaled}});
    }
    report.notes.push_back("cornell; splat = the lgh-splat-args + lgh-splat-tiles + lgh-splat-quads + lgh-splat passes; per-pass times from the frame "
                           "graph (lavapipe: host clock around one submission per pass), medians of --reps frames "
                           "after a warm-up, the LGH imported; overdraw = blended fragments per pixel with geometry "
                           "from one counting frame; the talk reports 135 -> 254 fragments and 15 -> 37 ms from 1K to "
                           "1M VPLs on an RTX 2080");
    return {};
}

GL_REGISTER_BENCH("splat", "LGH splat time and overdraw, 1K..1M VPLs; unshadowed LGH vs brute force (issue L3)",
                  bench_splat);

}  // namespace
