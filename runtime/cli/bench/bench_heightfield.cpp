// `gridlight bench heightfield`: the height-field GI passes (issue H1) on the built-in `terrain` scene at 256²,
// 512² and 1024² height samples (same 127.5 m extent), m = 32 azimuths, 2 samples per level, one bounce, with
// and without 2x sub-sampling: GPU time of a frame whose terrain changed (every height-field pass: upload,
// pyramids, visibility, bounce source, indirect, shading; the animated case, each timed frame is a new frame of
// the animation) and of a frame whose terrain did not (shading only), and the GPU memory the terrain holds —
// beside the talk's GTX 285 table (seed 002).
//
// `gridlight bench heightfield-error`: error against the Embree references vs time, on the terrain scene at
// 256² samples and a 256² image: for m in {4, 8, 16, 32, 64} and s in {1, 2, 4} samples per level (and m = 32,
// s = 2 with 2x sub-sampling), the GPU time of a rebuild frame; the mean horizon error against ray casting
// (16 x 16 probe receivers x 32 azimuths; depends on s only); the error of the visibility SH against the SH of
// the exact ray-cast visibility at the probes (depends on m and s); and the relmse of terrain.gi (and of its
// sky and indirect parts) against the path-traced reference (same environment function, albedo, one bounce,
// sun with exact shadows; --set spp=N paths per pixel, default 1024, split in two halves of different seeds
// whose mutual relmse estimates the reference's own noise).
//
// Times: GPU timestamps per pass (the frame graph's timing table), summed over the height-field passes; medians
// of --reps frames after one warm-up frame (1024²: at most 2 timed frames, no warm-up). The timing bench runs
// the G-buffer and the height-field passes on a graph of their own (no BVH: a 1024² terrain's 2.1M-triangle BVH
// exceeds lavapipe's 128 MiB storage-buffer range) at 512 x 512 pixels. The whole bench takes ~3-4 min here.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "ecs/components/terrain.h"
#include "render/cpu/heightfield_reference.h"
#include "render/gpu/gpu_scene.h"
#include "render/gpu_renderer.h"
#include "render/graph/vulkan_backend.h"
#include "render/passes/gbuffer.h"
#include "render/passes/heightfield.h"
#include "render/passes/pass_env.h"
#include "render/passes/pipeline_cache.h"
#include "render/passes/heightfield_params.h"
#include "render/scene_geometry.h"
#include "render/snapshot/extract.h"
#include "render/vk/context.h"
#include "runtime/cli/bench/bench.h"
#include "runtime/process.h"
#include "runtime/scene/terrain.h"
#include "runtime/scene/terrain_scene.h"
#include "shared/heightfield_march.h"

namespace {

double pass_ms(const render::FrameOutputs& out, const std::string& prefix, bool exact = false) {
    double ms = 0.0;
    for (const auto& p : out.passes)
        if (exact ? p.name == prefix : p.name.rfind(prefix, 0) == 0) ms += p.gpu_ms;
    return ms;
}

render::FrameRequest terrain_request() {
    render::FrameRequest req;
    req.exports = {"gbuffer.ids", "terrain.gi", "terrain.sky", "terrain.indirect"};
    return req;
}

// The talk's table (seed 002, GTX 285): frames per second as printed (three values under the "no ss / 2x ss"
// header; the paper's 36 Hz at 512² is the middle one), the memory table's "pyramid levels" column (33, 37, 41:
// 4·log2(N) + 1, i.e. samples along an azimuth at 4 samples per level) and memory without / with 2x
// sub-sampling.
struct TalkRow {
    int size;
    double fps[3];
    double samples_per_azimuth;
    double mb_no_ss, mb_2x;
};
constexpr TalkRow k_talk[] = {{256, {50, 125, 229}, 33, 17.4, 4.5},
                              {512, {12, 36, 73}, 37, 76, 20},
                              {1024, {3, 8, 19}, 41, 336, 88}};

// The height-field passes alone on a frame graph of their own: the G-buffer (which they read) and the
// heightfield-* passes, without the ray-tracing BVH and the direct pass (a 1024^2 terrain's 2.1M-triangle BVH
// exceeds lavapipe's 128 MiB storage-buffer range; the height-field passes never trace rays).
struct HfHarness {
    render::vk::Context& ctx;
    render::passes::PipelineCache pipelines;
    render::graph::VulkanBackend backend;
    render::GpuScene scene;
    render::passes::HeightfieldCache cache;
    explicit HfHarness(render::vk::Context& c) : ctx(c), pipelines(c), backend(c), scene(c) {}

    rt::Result<render::graph::ExecuteResult> frame(const render::FrameSnapshot& snap) {
        GL_TRY(scene.update(snap));
        render::graph::FrameGraph g(uint32_t(snap.width), uint32_t(snap.height));
        render::passes::PassEnv env{ctx, pipelines, snap, scene, nullptr, 4, {}};
        env.h = render::passes::import_scene(g, scene, nullptr);
        GL_TRY_ASSIGN(render::passes::GBuffer gb, render::passes::add_gbuffer(g, env));
        GL_TRY_ASSIGN(render::passes::HeightfieldOutputs hf, render::passes::add_heightfield(g, env, gb, cache));
        g.export_resource(hf.gi);
        GL_TRY(g.compile());
        return backend.execute(g);
    }
};

double timing_ms(const render::graph::ExecuteResult& r, const std::string& prefix) {
    double ms = 0.0;
    for (const auto& t : r.timings)
        if (t.name.rfind(prefix, 0) == 0) ms += t.gpu_ms;
    return ms;
}

rt::Status bench_heightfield(const cli::BenchArgs& args, cli::BenchReport& report) {
    rt::tune_process_for_vulkan();
    GL_TRY_ASSIGN(auto ctx, render::vk::Context::create({}));
    report.device = ctx->info().describe();
    const std::vector<int> sizes = args.quick ? std::vector<int>{64, 128} : std::vector<int>{256, 512, 1024};
    const int image = args.width > 0 ? args.width : 512;
    for (int n : sizes) {
        for (uint32_t ss : {1u, 2u}) {
            rt::TerrainSceneOptions opt;
            opt.samples = n;
            opt.cell_size = 0.5f * 255.0f / float(n - 1);
            rt::Scene scene = rt::make_terrain_scene(opt);
            render::Extractor ex;
            render::ExtractRequest req;
            req.width = req.height = image;
            HfHarness h(*ctx);
            // 1024^2: at most 2 timed frames and no warm-up (a rebuild frame there takes ~10-40 s on lavapipe;
            // the timestamps time the GPU work alone, and lavapipe compiles the shaders when the pipelines are
            // created, before the first timed frame, so the first frame is not slower on the GPU).
            const bool big = n >= 1024;
            const int reps = big ? std::min(args.repetitions, 2) : args.repetitions;
            const int first_timed = big ? 0 : 1;
            std::vector<double> rebuild, vis, bounce, ind, pyr, shade_static;
            render::FrameSnapshot last;
            for (int f = 0; f < reps + first_timed; ++f) {
                // Each frame is a new frame of the animation: the heights change, everything is rebuilt.
                ecs::FrameContext fc{uint64_t(f), f ? scene.frame_seconds : 0.0, double(f) * scene.frame_seconds};
                rt::animate_terrain(scene, fc);
                req.frame = uint64_t(f);
                req.time = fc.time;
                GL_TRY_ASSIGN(render::FrameSnapshot snap, ex.extract(scene, req));
                snap.terrains[0].gi.subsample = ss;
                GL_TRY_ASSIGN(render::graph::ExecuteResult r, h.frame(snap));
                last = std::move(snap);
                if (f < first_timed) continue;  // warm-up
                rebuild.push_back(timing_ms(r, "heightfield-"));
                vis.push_back(timing_ms(r, "heightfield-visibility"));
                bounce.push_back(timing_ms(r, "heightfield-bounce"));
                ind.push_back(timing_ms(r, "heightfield-indirect"));
                pyr.push_back(timing_ms(r, "heightfield-height-pyramid") + timing_ms(r, "heightfield-radiance-pyramid"));
            }
            // The static case: the same snapshot again, nothing changed: the shading pass only.
            for (int f = 0; f < std::max(reps, 1); ++f) {
                GL_TRY_ASSIGN(render::graph::ExecuteResult r, h.frame(last));
                shade_static.push_back(timing_ms(r, "heightfield-"));
            }
            const shared::HfParams p = render::passes::heightfield_params(last, last.terrains[0]);
            const double mb = double(h.cache.bytes()) / (1024.0 * 1024.0);
            const double ms = cli::median(rebuild);
            cli::BenchRow row = {{"samples", double(n)},
                                 {"triangles", 2.0 * (n - 1) * (n - 1)},
                                 {"subsample", double(ss)},
                                 {"azimuths", double(p.azimuths)},
                                 {"samples_per_level", double(p.samples_per_level)},
                                 {"samples_per_azimuth", double(p.max_samples)},
                                 {"receivers", double(p.rec_w) * p.rec_d},
                                 {"dynamic_frame_ms", ms},
                                 {"dynamic_fps", 1000.0 / ms},
                                 {"visibility_ms", cli::median(vis)},
                                 {"bounce_ms", cli::median(bounce)},
                                 {"indirect_ms", cli::median(ind)},
                                 {"pyramids_ms", cli::median(pyr)},
                                 {"static_frame_ms", cli::median(shade_static)},
                                 {"memory_mb", mb},
                                 {"timed_frames", double(rebuild.size())}};
            for (const TalkRow& t : k_talk)
                if (t.size == n) {
                    row.push_back({"talk_fps_col1", t.fps[0]});
                    row.push_back({"talk_fps_col2", t.fps[1]});
                    row.push_back({"talk_fps_col3", t.fps[2]});
                    row.push_back({"talk_samples_per_azimuth", t.samples_per_azimuth});
                    row.push_back({"talk_memory_mb", ss == 1 ? t.mb_no_ss : t.mb_2x});
                }
            report.rows.push_back(row);
            const std::string tag = rt::str(n, ss == 2 ? "_ss2" : "");
            report.figure("dynamic_ms_" + tag, ms);
            report.figure("static_ms_" + tag, cli::median(shade_static));
            report.figure("memory_mb_" + tag, mb);
            std::fprintf(stderr, "heightfield %d^2 ss%u: %.1f ms dynamic (visibility %.1f, bounce %.1f, indirect %.1f), "
                                 "%.1f ms static, %.1f MB\n",
                         n, ss, ms, cli::median(vis), cli::median(bounce), cli::median(ind), cli::median(shade_static), mb);
        }
    }
    report.notes.push_back(rt::str("terrain scene (animated), output ", image, "x", image, "; the G-buffer and the "
                                   "heightfield-* passes on their own graph (no BVH, no direct pass); GPU timestamps "
                                   "summed over the heightfield-* passes; medians of --reps frames after one warm-up "
                                   "(1024^2: <= 2 frames, no warm-up); memory = the GPU buffers the terrain holds"));
    report.notes.push_back("talk table (GTX 285, 2009): fps as printed per row (three values under 'no ss / 2x ss'; "
                           "the paper's 36 Hz at 512^2 is the middle value); memory without / with 2x sub-sampling");
    return {};
}

// --- error vs time

// The height pyramid of terrain `t` on the host (what heightfield-height-pyramid computes).
std::vector<float> host_height_pyramid(const shared::HfParams& p, const render::TerrainSnapshot& t) {
    std::vector<float> heights(render::passes::heightfield_pyramid_entries(p), 0.0f);
    const size_t n0 = size_t(p.width) * p.depth;
    for (size_t i = 0; i < n0; ++i) heights[i] = t.heights->heights[i] * t.height_scale;
    for (uint32_t l = 1; l < p.levels; ++l)
        for (uint32_t y = 0; y < p.level_d[l]; ++y)
            for (uint32_t x = 0; x < p.level_w[l]; ++x) {
                const uint32_t sw = p.level_w[l - 1], sd = p.level_d[l - 1], so = p.level_offset[l - 1];
                const uint32_t x0 = std::min(2 * x, sw - 1), x1 = std::min(2 * x + 1, sw - 1);
                const uint32_t y0 = std::min(2 * y, sd - 1), y1 = std::min(2 * y + 1, sd - 1);
                heights[p.level_offset[l] + y * p.level_w[l] + x] =
                    shared::hf_box4(heights[so + y0 * sw + x0], heights[so + y0 * sw + x1], heights[so + y1 * sw + x0],
                                    heights[so + y1 * sw + x1]);
            }
    return heights;
}

// The probe receivers of the horizon and visibility errors: a 16 x 16 grid of height samples.
constexpr int k_probe_grid = 16;
glm::uvec2 probe_sample(int gi, int gj, const render::TerrainSnapshot& t) {
    return {uint32_t((gi + 0.5) * t.width / k_probe_grid), uint32_t((gj + 0.5) * t.depth / k_probe_grid)};
}

// Mean |horizon angle - ray-cast horizon angle| (degrees) over the probes x 32 azimuths: the per-direction
// horizon of the multi-resolution march (depends on the samples per level, not on the number of azimuths).
double mean_abs_horizon_error_deg(const render::FrameSnapshot& snap, const render::cpu::RayScene& rays,
                                  const render::TerrainSnapshot& t) {
    const shared::HfParams p = render::passes::heightfield_params(snap, t);
    const std::vector<float> heights = host_height_pyramid(p, t);
    shared::HfData data;
    data.params = &p;
    data.heights = heights.data();
    double sum = 0.0;
    int count = 0;
    const int az = 32;
    for (int gj = 0; gj < k_probe_grid; ++gj)
        for (int gi = 0; gi < k_probe_grid; ++gi) {
            const glm::uvec2 q = probe_sample(gi, gj, t);
            const float h0 = shared::hf_height_sample(q.x, q.y, data);
            for (int a = 0; a < az; ++a) {
                const float phi = float(2.0 * 3.14159265358979 * (a + 0.5) / az);
                const glm::vec2 pos{float(q.x), float(q.y)};
                const float got = shared::hf_horizon_sin(pos, h0, glm::vec2(std::cos(phi), std::sin(phi)), data);
                const float ref = render::cpu::reference_horizon_sin(rays, t, pos, phi, 20);
                sum += std::abs(std::asin(double(got)) - std::asin(double(ref))) * 180.0 / 3.14159265358979;
                ++count;
            }
        }
    return sum / count;
}

// The whole visibility function of the method (m azimuths, tent-blended, NLP -> SH order 4) against the SH of
// the exact (ray-cast) visibility at the probes: this is the error that depends on m as well as on s.
struct VisibilityError {
    double rel_l2 = 0.0;        // mean over probes of |V - V_ref| / |V_ref| (16 SH coefficients)
    double sky_fraction = 0.0;  // mean over probes of |visible solid angle - reference| / 2π
};
VisibilityError visibility_error(const render::FrameSnapshot& snap, const render::TerrainSnapshot& t,
                                 const std::vector<shared::HfSh>& ref) {
    render::TerrainSnapshot t1 = t;
    t1.gi.subsample = 1;  // receivers = height samples
    const shared::HfParams p = render::passes::heightfield_params(snap, t1);
    const std::vector<float> heights = host_height_pyramid(p, t1);
    shared::HfData data;
    data.params = &p;
    data.heights = heights.data();
    VisibilityError e;
    size_t k = 0;
    const double y0_to_fraction = std::sqrt(4.0 * 3.14159265358979) / (2.0 * 3.14159265358979);
    for (int gj = 0; gj < k_probe_grid; ++gj)
        for (int gi = 0; gi < k_probe_grid; ++gi, ++k) {
            const glm::uvec2 q = probe_sample(gi, gj, t1);
            const shared::HfSh v = shared::hf_receiver_visibility(q.x, q.y, data);
            double d2 = 0.0, r2 = 0.0;
            for (int c = 0; c < 16; ++c) {
                const double d = double(v.c[c]) - double(ref[k].c[c]);
                d2 += d * d;
                r2 += double(ref[k].c[c]) * double(ref[k].c[c]);
            }
            e.rel_l2 += std::sqrt(d2 / std::max(r2, 1e-30));
            e.sky_fraction += std::abs(double(v.c[0]) - double(ref[k].c[0])) * y0_to_fraction;
        }
    e.rel_l2 /= double(k);
    e.sky_fraction /= double(k);
    return e;
}

rt::Status bench_heightfield_error(const cli::BenchArgs& args, cli::BenchReport& report) {
    rt::tune_process_for_vulkan();
    GL_TRY_ASSIGN(auto ctx, render::vk::Context::create({}));
    report.device = ctx->info().describe();
    const int n = args.quick ? 64 : 256;
    const int image = args.width > 0 ? args.width : (args.quick ? 64 : 256);
    rt::TerrainSceneOptions opt;
    opt.samples = n;
    opt.cell_size = 0.5f * 255.0f / float(n - 1);
    opt.animated = false;
    rt::Scene scene = rt::make_terrain_scene(opt);
    render::Extractor ex;
    render::ExtractRequest req;
    req.width = req.height = image;
    GL_TRY_ASSIGN(render::FrameSnapshot snap, ex.extract(scene, req));

    // The references on the CPU (Embree).
    render::SceneGeometry geometry;
    GL_TRY(geometry.update(snap));
    GL_TRY_ASSIGN(auto rays, render::cpu::RayScene::create(geometry.scene()));
    const render::cpu::GBufferImages g = render::cpu::cpu_gbuffer(snap, *rays);
    std::vector<shared::HfSh> vis_ref;
    for (int gj = 0; gj < k_probe_grid; ++gj)
        for (int gi = 0; gi < k_probe_grid; ++gi) {
            const glm::uvec2 q = probe_sample(gi, gj, snap.terrains[0]);
            vis_ref.push_back(render::cpu::reference_visibility_sh(*rays, snap.terrains[0], glm::vec2(q), 256));
        }
    const int spp = args.settings.is_set("spp") ? int(args.settings.integer("spp")) : (args.quick ? 64 : 1024);
    render::cpu::TerrainReferenceOptions ro;
    ro.spp = std::max(spp / 2, 1);
    const auto t0 = std::chrono::steady_clock::now();
    ro.seed = 1;
    const render::cpu::TerrainReference ref_a = render::cpu::reference_terrain_gi(snap, g, *rays, ro);
    ro.seed = 2;
    const render::cpu::TerrainReference ref_b = render::cpu::reference_terrain_gi(snap, g, *rays, ro);
    const double ref_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    auto average = [](const rt::Image& a, const rt::Image& b) {
        rt::Image o = a;
        for (size_t i = 0; i < o.rgba.size(); ++i) o.rgba[i] = 0.5f * (a.rgba[i] + b.rgba[i]);
        return o;
    };
    const rt::Image ref_gi = average(ref_a.gi, ref_b.gi), ref_sky = average(ref_a.sky, ref_b.sky),
                    ref_ind = average(ref_a.indirect, ref_b.indirect);

    GL_TRY_ASSIGN(auto gpu, render::GpuRenderer::create(*ctx));
    std::vector<uint8_t> mask;
    auto masked = [&](const rt::Image& a, const rt::Image& b) {
        // relmse (DESIGN.md §12) over the terrain pixels both G-buffers agree on.
        double mean = 0.0;
        size_t cnt = 0;
        for (size_t i = 0; i < mask.size(); ++i)
            if (mask[i]) {
                for (int k = 0; k < 3; ++k) mean += b.rgba[i * 4 + k];
                cnt += 3;
            }
        mean /= double(std::max<size_t>(cnt, 1));
        double e = 0.0;
        for (size_t i = 0; i < mask.size(); ++i)
            if (mask[i])
                for (int k = 0; k < 3; ++k) {
                    const double d = double(a.rgba[i * 4 + k]) - b.rgba[i * 4 + k], r = b.rgba[i * 4 + k];
                    e += d * d / (r * r + (0.01 * mean) * (0.01 * mean));
                }
        return e / double(std::max<size_t>(cnt, 1));
    };
    auto rel_l1 = [&](const rt::Image& a, const rt::Image& b) {
        double d = 0.0, r = 0.0;
        for (size_t i = 0; i < mask.size(); ++i)
            if (mask[i])
                for (int k = 0; k < 3; ++k) {
                    d += std::abs(double(a.rgba[i * 4 + k]) - b.rgba[i * 4 + k]);
                    r += std::abs(double(b.rgba[i * 4 + k]));
                }
        return d / std::max(r, 1e-30);
    };
    auto sum_of = [&](const rt::Image& a) {
        double s = 0.0;
        for (size_t i = 0; i < mask.size(); ++i)
            if (mask[i]) s += a.rgba[i * 4] + a.rgba[i * 4 + 1] + a.rgba[i * 4 + 2];
        return s;
    };
    bool first = true;
    double noise_floor = 0.0, noise_floor_ind = 0.0;
    const std::vector<uint32_t> ms = args.quick ? std::vector<uint32_t>{4, 32} : std::vector<uint32_t>{4, 8, 16, 32, 64};
    const std::vector<uint32_t> ss = args.quick ? std::vector<uint32_t>{2} : std::vector<uint32_t>{1, 2, 4};
    for (uint32_t s : ss) {
        render::TerrainSnapshot t = snap.terrains[0];
        t.gi.samples_per_level = s;
        const double horizon_err = mean_abs_horizon_error_deg(snap, *rays, t);
        // (m, sub-sampling): every m without sub-sampling, and m = 32 with 2x sub-sampling at s = 2.
        std::vector<std::pair<uint32_t, uint32_t>> configs;
        for (uint32_t m : ms) configs.push_back({m, 1u});
        if (s == 2) configs.push_back({32u, 2u});
        for (const auto& [m, sub] : configs) {
            render::FrameSnapshot sn = snap;
            sn.terrains[0].gi.azimuths = m;
            sn.terrains[0].gi.samples_per_level = s;
            sn.terrains[0].gi.subsample = sub;
            std::vector<double> times;
            render::FrameOutputs out;
            for (int r = 0; r <= args.repetitions; ++r) {
                // A fresh height field revision per frame forces the rebuild (same heights).
                auto heights = std::make_shared<rt::HeightFieldData>(*sn.terrains[0].heights);
                heights->revision += uint32_t(r + 1);
                sn.terrains[0].heights = heights;
                sn.terrains[0].heights_revision = heights->revision;
                GL_TRY_ASSIGN(out, gpu->render(sn, terrain_request()));
                if (r > 0) times.push_back(pass_ms(out, "heightfield-"));
            }
            if (first) {
                const rt::Image& ids = out.images.at("gbuffer.ids");
                mask.assign(ids.pixel_count(), 0);
                for (size_t i = 0; i < mask.size(); ++i)
                    mask[i] = ids.rgba[i * 4] == float(snap.terrains[0].instance + 1) &&
                              g.ids.rgba[i * 4] == ids.rgba[i * 4];
                noise_floor = masked(ref_a.gi, ref_b.gi) / 4.0;  // two independent halves: ≈ 4 x the mean's
                noise_floor_ind = masked(ref_a.indirect, ref_b.indirect) / 4.0;
                first = false;
            }
            render::TerrainSnapshot tv = sn.terrains[0];
            const VisibilityError ve = visibility_error(sn, tv, vis_ref);
            const double e_gi = masked(out.images.at("terrain.gi"), ref_gi);
            const double e_sky = masked(out.images.at("terrain.sky"), ref_sky);
            const double e_ind = masked(out.images.at("terrain.indirect"), ref_ind);
            const double ratio = sum_of(out.images.at("terrain.indirect")) / std::max(sum_of(ref_ind), 1e-30);
            const double l1_gi = rel_l1(out.images.at("terrain.gi"), ref_gi);
            const double l1_ind = rel_l1(out.images.at("terrain.indirect"), ref_ind);
            report.rows.push_back({{"azimuths", double(m)},
                                   {"samples_per_level", double(s)},
                                   {"subsample", double(sub)},
                                   {"gpu_ms", cli::median(times)},
                                   {"horizon_error_deg", horizon_err},
                                   {"visibility_sh_rel_l2", ve.rel_l2},
                                   {"sky_fraction_error", ve.sky_fraction},
                                   {"relmse_gi", e_gi},
                                   {"relmse_sky", e_sky},
                                   {"relmse_indirect", e_ind},
                                   {"rel_l1_gi", l1_gi},
                                   {"rel_l1_indirect", l1_ind},
                                   {"indirect_mean_ratio", ratio}});
            std::fprintf(stderr,
                         "m=%2u s=%u ss=%u: %.1f ms, horizon %.2f deg, visibility SH %.4f (sky fraction %.4f), relmse gi %.5f sky %.5f indirect %.4f; rel. L1 gi %.4f "
                         "indirect %.4f (mean x%.3f)\n",
                         m, s, sub, cli::median(times), horizon_err, ve.rel_l2, ve.sky_fraction, e_gi, e_sky, e_ind, l1_gi, l1_ind, ratio);
            if (m == 32 && s == 2 && sub == 2) {
                report.figure(rt::str("relmse_gi_m32_ss2_", n), e_gi);
                report.figure(rt::str("relmse_indirect_m32_ss2_", n), e_ind);
                report.figure(rt::str("gpu_ms_m32_ss2_", n), cli::median(times));
            }
            if (m == 32 && s == 2 && sub == 1) {
                report.figure(rt::str("relmse_gi_m32_", n), e_gi);
                report.figure(rt::str("relmse_sky_m32_", n), e_sky);
                report.figure(rt::str("relmse_indirect_m32_", n), e_ind);
                report.figure(rt::str("rel_l1_gi_m32_", n), l1_gi);
                report.figure(rt::str("rel_l1_indirect_m32_", n), l1_ind);
                report.figure(rt::str("gpu_ms_m32_", n), cli::median(times));
                report.figure(rt::str("horizon_error_deg_s2_", n), horizon_err);
            }
        }
    }
    report.figure("reference_noise_relmse_gi", noise_floor);
    report.figure("reference_noise_relmse_indirect", noise_floor_ind);
    report.figure("reference_noise_rel_l1_indirect", rel_l1(ref_a.indirect, ref_b.indirect) / 2.0);
    report.figure("reference_spp", double(ro.spp * 2));
    report.figure("reference_seconds", ref_s);
    report.notes.push_back(rt::str("terrain scene ", n, "^2 samples, image ", image, "^2, reference ", ro.spp * 2,
                                   " spp (two seeds), default method m = 32, s = 2, one bounce, no sub-sampling"));
    return {};
}

}  // namespace

GL_REGISTER_BENCH("heightfield", "height-field GI (issue H1): GPU time per frame and memory at 256^2, 512^2, 1024^2 "
                                 "height fields, m = 32, with and without 2x sub-sampling, beside the talk's table",
                  bench_heightfield);
GL_REGISTER_BENCH("heightfield-error", "height-field GI (issue H1): horizon and image error against the Embree "
                                       "references vs GPU time as azimuths and samples per level vary",
                  bench_heightfield_error);
