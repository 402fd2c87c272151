// `gridlight bench arena` (issue 18): the arena game level at 256x256 with N small coloured point lights of
// unbounded range (N = 100, 1K, 10K, 100K; their total power constant), the sun as the key light emitting VPLs
// (gi = lgh, 4096 paths x 2 bounces), the lights, the ball and the camera animated (every frame re-uploads the
// members and rebuilds both hierarchies). Two ways of lighting the point lights, in one run:
//   lgh        direct.many_lights = on: the members' isotropic LGH, k = shadow.samples shadow rays per pixel and the
//              ratio estimator (passes many-*)
//   per-light  direct.many_lights = off: one shadow ray per light per pixel in the `direct` pass. Its cost is linear
//              in pixels x lights, so the `direct` pass is timed on a smaller frame of the same view (s x s pixels,
//              s chosen so that s^2 N stays near 4M rays) and scaled by 256^2 / s^2; the rest of its frame is the
//              LGH frame's passes other than many-* and direct (identical work: G-buffer, VPLs, indirect, compose).
// Figures: frame times per N for both, lgh_growth_1k_100k = LGH frame at 100K / at 1K (acceptance: <= 3), and
// the error of the LGH path against the per-light path with exact shadows: relmse of the point lights' light
// ("many.direct" against a CPU-mirror `direct` of the same frame with the sun off and direct.many_lights=off,
// Embree shadow rays), over a strided pixel subset of the 256x256 frame (stride 1, 4, 8, 16 for the four N).
//
// Times: the frame graph's pass times (lavapipe: host clock around one submission per pass), medians of --reps
// animated frames after a warm-up frame. Host work (extracting 100K lights, uploading them) is not included.
#include <algorithm>
#include <cmath>
#include <map>

#include "ecs/components/directional_light.h"
#include "ecs/schedule.h"
#include "render/cpu/cpu_renderer.h"
#include "render/cpu/ray_scene.h"
#include "render/gpu_renderer.h"
#include "render/scene_geometry.h"
#include "render/snapshot/extract.h"
#include "render/vk/context.h"
#include "runtime/cli/bench/bench.h"
#include "runtime/cli/frame_figures.h"
#include "runtime/metrics/image_diff.h"
#include "runtime/scene/animation.h"
#include "runtime/scene/builtin_arena.h"

namespace {

rt::Result<rt::Settings> with(const rt::Settings& base, std::initializer_list<std::pair<const char*, std::string>> kv) {
    rt::Settings s = base;
    for (const auto& [k, v] : kv) GL_TRY(s.set(k, v));
    return s;
}

double many_ms(const render::FrameOutputs& o) {
    double t = 0;
    for (const auto& p : o.passes)
        if (p.name.rfind("many-", 0) == 0) t += p.gpu_ms;
    return t;
}

// The many-light passes by stage: the hierarchy's build, the splat (with its args and slot clear), the shadow rays,
// the denoise.
struct ManyStages {
    double build = 0, splat = 0, trace = 0, denoise = 0;
};
ManyStages many_stages(const render::FrameOutputs& o) {
    ManyStages m;
    for (const auto& p : o.passes) {
        if (p.name.rfind("many-", 0) != 0) continue;
        if (p.name == "many-shadow-trace") m.trace += p.gpu_ms;
        else if (p.name == "many-shadow-denoise") m.denoise += p.gpu_ms;
        else if (p.name.rfind("many-lgh-splat", 0) == 0 || p.name == "many-shadow-clear") m.splat += p.gpu_ms;
        else m.build += p.gpu_ms;
    }
    return m;
}

rt::Result<render::FrameSnapshot> snapshot(render::Extractor& ex, const rt::Scene& scene, int w, int h,
                                           const rt::Settings& s, uint64_t frame, double time) {
    render::ExtractRequest req;
    req.width = w;
    req.height = h;
    req.overrides = s;
    if (!s.is_set("temporal")) GL_TRY(req.overrides.set("temporal", "off"));
    req.frame = frame;
    req.time = time;
    return ex.extract(scene, req);
}

rt::Status bench_arena(const cli::BenchArgs& args, cli::BenchReport& report) {
    GL_TRY_ASSIGN(auto ctx, render::vk::Context::create({}));
    report.device = ctx->info().describe();
    const int size = args.width > 0 ? args.width : (args.quick ? 64 : 256);
    const int reps = std::max(1, args.repetitions);
    const std::vector<uint32_t> counts =
        args.quick ? std::vector<uint32_t>{100, 1000} : std::vector<uint32_t>{100, 1000, 10000, 100000};
    const double dt = 1.0 / 30.0;
    GL_TRY_ASSIGN(const rt::Settings base, with(args.settings, {{"gi", "lgh"}}));
    std::map<uint32_t, double> lgh_frame;

    for (uint32_t n : counts) {
        rt::ArenaOptions ao;
        ao.point_lights = n;
        ao.light_range = 0.0f;
        ao.sun_vpl_paths = 4096;
        rt::Scene scene = rt::make_arena(ao);
        GL_TRY_ASSIGN(auto renderer, render::GpuRenderer::create(*ctx));
        render::Extractor ex;

        // The LGH path: animated frames.
        GL_TRY_ASSIGN(const rt::Settings on, with(base, {{"direct.many_lights", "on"}}));
        std::vector<double> frame, many, direct_on, rest, build, splat, trace, denoise;
        double grid_lights = 0, levels = 0;
        ecs::FrameContext fc{};
        for (int r = 0; r <= reps; ++r) {
            rt::animate(scene.registry, fc);
            GL_TRY_ASSIGN(render::FrameSnapshot snap, snapshot(ex, scene, size, size, on, fc.frame, fc.time));
            GL_TRY_ASSIGN(render::FrameOutputs o, renderer->render(snap, {}));
            fc = fc.next(dt);
            if (r == 0) continue;
            frame.push_back(cli::frame_ms(o));
            many.push_back(many_ms(o));
            const ManyStages ms = many_stages(o);
            build.push_back(ms.build);
            splat.push_back(ms.splat);
            trace.push_back(ms.trace);
            denoise.push_back(ms.denoise);
            direct_on.push_back(cli::pass_ms(o, "direct"));
            rest.push_back(cli::frame_ms(o) - many_ms(o) - cli::pass_ms(o, "direct"));
            grid_lights = o.counters["many.grid_lights"];
            levels = o.counters["many.levels"];
        }
        lgh_frame[n] = cli::median(frame);

        // The per-light path's `direct` pass on a smaller frame of the same (first) view, scaled by the pixels.
        int s = size;
        while (s > 8 && double(s) * s * n > 4.5e6) s /= 2;
        GL_TRY_ASSIGN(const rt::Settings off, with(base, {{"direct.many_lights", "off"}}));
        std::vector<double> direct_off;
        {
            rt::Scene still = rt::make_arena(ao);
            GL_TRY_ASSIGN(auto r2, render::GpuRenderer::create(*ctx));
            render::Extractor ex2;
            for (int r = 0; r <= std::min(reps, 3); ++r) {
                GL_TRY_ASSIGN(render::FrameSnapshot snap, snapshot(ex2, still, s, s, off, uint64_t(r), 0.0));
                GL_TRY_ASSIGN(render::FrameOutputs o, r2->render(snap, {}));
                if (r > 0) direct_off.push_back(cli::pass_ms(o, "direct"));
            }
        }
        const double scale = double(size) * size / (double(s) * s);
        const double per_light_direct = cli::median(direct_off) * scale;
        const double per_light_frame = cli::median(rest) + per_light_direct;

        // Error of the LGH path against exact per-light shadows, on a strided pixel subset (sun off: the point
        // lights' light alone).
        const int stride = n <= 100 ? 1 : (n <= 1000 ? 4 : (n <= 10000 ? 8 : 16));
        double relmse = 0;
        {
            rt::Scene dark = rt::make_arena(ao);
            std::vector<ecs::Entity> suns;
            for (auto [e, l] : dark.registry.view<ecs::DirectionalLight>().each()) {
                (void)l;
                suns.push_back(e);
            }
            for (ecs::Entity e : suns) dark.registry.replace<ecs::DirectionalLight>(e, ecs::DirectionalLight{glm::vec3(0.0f), 0.0f});
            GL_TRY_ASSIGN(const rt::Settings lon, with(on, {{"gi", "direct"}}));
            GL_TRY_ASSIGN(const rt::Settings loff, with(off, {{"gi", "direct"}}));
            GL_TRY_ASSIGN(auto r3, render::GpuRenderer::create(*ctx));
            render::Extractor ex3;
            GL_TRY_ASSIGN(render::FrameSnapshot snap, snapshot(ex3, dark, size, size, lon, 0, 0.0));
            render::FrameRequest fr;
            fr.exports = {"many.direct", "gbuffer.position", "gbuffer.normal", "gbuffer.albedo", "gbuffer.motion"};
            GL_TRY_ASSIGN(render::FrameOutputs o, r3->render(snap, fr));
            render::cpu::GBufferImages gb;
            gb.position = cli::every_nth_pixel(o.images.at("gbuffer.position"), stride);
            gb.normal = cli::every_nth_pixel(o.images.at("gbuffer.normal"), stride);
            gb.albedo = cli::every_nth_pixel(o.images.at("gbuffer.albedo"), stride);
            render::Extractor ex4;
            GL_TRY_ASSIGN(render::FrameSnapshot ref_snap, snapshot(ex4, dark, gb.position.width, gb.position.height, loff, 0, 0.0));
            render::SceneGeometry geometry;
            GL_TRY(geometry.update(ref_snap));
            GL_TRY_ASSIGN(auto rays, render::cpu::RayScene::create(geometry.scene()));
            const rt::Image ref = render::cpu::cpu_direct(ref_snap, gb, rays.get());
            const rt::Image lgh = cli::every_nth_pixel(o.images.at("many.direct"), stride);
            GL_TRY_ASSIGN(relmse, rt::metrics::relmse(lgh, ref));
        }

        report.rows.push_back(cli::BenchRow{{"lights", double(n)},
                                            {"size", double(size)},
                                            {"lgh_frame_ms", lgh_frame[n]},
                                            {"lgh_many_passes_ms", cli::median(many)},
                                            {"many_build_ms", cli::median(build)},
                                            {"many_splat_ms", cli::median(splat)},
                                            {"many_trace_ms", cli::median(trace)},
                                            {"many_denoise_ms", cli::median(denoise)},
                                            {"lgh_direct_pass_ms", cli::median(direct_on)},
                                            {"other_passes_ms", cli::median(rest)},
                                            {"many_levels", levels},
                                            {"many_grid_lights", grid_lights},
                                            {"per_light_direct_ms_measured", cli::median(direct_off)},
                                            {"per_light_direct_size", double(s)},
                                            {"per_light_direct_ms_scaled", per_light_direct},
                                            {"per_light_frame_ms", per_light_frame},
                                            {"speedup", per_light_frame / lgh_frame[n]},
                                            {"relmse_vs_per_light", relmse},
                                            {"relmse_stride", double(stride)}});
        const std::string tag = n >= 1000 ? std::to_string(n / 1000) + "k" : std::to_string(n);
        report.figure("lgh_frame_ms_" + tag, lgh_frame[n]);
        report.figure("per_light_frame_ms_" + tag, per_light_frame);
        report.figure("relmse_lgh_vs_per_light_" + tag, relmse);
    }
    if (lgh_frame.count(1000) && lgh_frame.count(100000))
        report.figure("lgh_growth_1k_100k", lgh_frame[100000] / lgh_frame[1000]);
    if (lgh_frame.count(100) && lgh_frame.count(1000))
        report.figure("lgh_growth_100_1k", lgh_frame[1000] / lgh_frame[100]);
    report.notes.push_back(rt::str(
        "arena, ", size, "x", size, ", gi=lgh with the sun emitting VPLs (4096 paths x 2 bounces), N point lights of "
        "range 0 (total power of 300 arena lights), lights/ball/camera animated at 30 fps so both hierarchies are "
        "rebuilt every frame; pass times from the frame graph (lavapipe: host clock around one submission per pass), "
        "medians of ", reps, " frames after a warm-up; per-light: the direct pass timed on an s x s frame of the first "
        "view (s^2 N <= 4.5M rays) and scaled by the pixel count, plus the LGH frame's passes other than many-* and "
        "direct; relmse: many.direct (GPU) against the CPU mirror's exact per-light direct light (sun off), on every "
        "stride-th pixel of the frame"));
    return {};
}

GL_REGISTER_BENCH("arena", "many direct lights (issue 18): arena frame time vs N point lights, LGH vs one shadow ray "
                           "per light; lgh_growth_1k_100k; error vs exact per-light shadows",
                  bench_arena);

}  // namespace
