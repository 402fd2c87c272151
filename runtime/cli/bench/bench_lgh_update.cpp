// `gridlight bench lgh-update` (issue D1): the dynamic LGH update against a full rebuild, on the GPU
// (render/lgh/update.h) and on the CPU mirror (render/cpu/lgh_update.h, TBB), in one run. Synthetic room VPLs
// (render/lgh/synthetic.h, seed 7), 1M of them (--quick: 100K; --set vpl.count=N another count); 0.1 %, 1 % and
// 10 % of them changed in two patterns:
//   coherent   the VPLs nearest to one point (the bounces of one moving light among many), moved 5 cm;
//   scattered  VPLs drawn at random over the room, moved 5 cm.
// Each timed update moves its VPLs and the next moves them back, so every repetition starts from the same set.
// GPU times: the frame graph's per-pass timings summed over the update's passes (lavapipe: host clock around one
// submission per pass); the rebuild it replaces is the fixed-point gather build of the same VPLs on the same grid
// (LghGrid::Mode::given); medians of --reps after a warm-up. The changed VPLs are uploaded before, untimed (in a
// renderer they are the regenerated slots, already on the device) and paired (added[i] replaces removed[i], as a
// regenerated slot does). Figures: update_vs_rebuild_<p>_<pattern> =
// GPU update / GPU rebuild; cpu_update_vs_rebuild_<p>_<pattern> the same on the CPU (host wall clock). Rows: the
// update's passes, whether the cell occupancy changed, whether it rebuilt, and that the result equals a fresh
// build bit for bit. Frame part: the renderer on cornell with 100 point-light emitters (--quick: 10) sharing the VPL
// count (one emitter: 1 % of the VPLs), one light moved per frame, lgh.update on and off in alternation: the VPL
// and LGH passes' time per frame (frame_vpl_lgh_ms_update / _rebuild, their ratio frame_update_vs_rebuild) and
// the LGH passes' alone (frame_lgh_update_vs_rebuild).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <random>

#include "ecs/components/point_light.h"
#include "ecs/components/transform.h"
#include "ecs/components/vpl_emitter.h"
#include "render/cpu/lgh_update.h"
#include "render/gpu_renderer.h"
#include "render/lgh/runner.h"
#include "render/snapshot/extract.h"
#include "runtime/scene/builtin_scenes.h"
#include "render/lgh/synthetic.h"
#include "render/lgh/update.h"
#include "render/passes/pipeline_cache.h"
#include "render/vk/context.h"
#include "runtime/cli/bench/bench.h"
#include "runtime/cli/frame_figures.h"

namespace {

using render::cpu::CpuLghUpdater;
namespace lgh = render::lgh;
namespace vk = render::vk;

const char* pct_name(double fraction) { return fraction == 0.001 ? "0.1pct" : fraction == 0.01 ? "1pct" : "10pct"; }

// The indices of `n` VPLs: the nearest to a VPL picked at random (coherent), or drawn at random (scattered).
std::vector<size_t> pick(const std::vector<shared::Vpl>& vpls, size_t n, bool coherent, std::mt19937& rng) {
    std::vector<size_t> idx(vpls.size());
    for (size_t i = 0; i < idx.size(); ++i) idx[i] = i;
    if (coherent) {
        const glm::vec3 c = vpls[std::uniform_int_distribution<size_t>(0, vpls.size() - 1)(rng)].position;
        auto d2 = [&](size_t i) {
            const glm::vec3 d = vpls[i].position - c;
            return glm::dot(d, d);
        };
        std::nth_element(idx.begin(), idx.begin() + std::ptrdiff_t(n), idx.end(),
                         [&](size_t a, size_t b) { return d2(a) < d2(b); });
    } else {
        std::shuffle(idx.begin(), idx.end(), rng);
    }
    idx.resize(n);
    return idx;
}

bool same_as_fresh(const CpuLghUpdater& up, const std::vector<shared::Vpl>& vpls) {
    render::cpu::CpuLghOptions o;
    o.accumulation = render::lgh::Accumulation::fixed64;
    auto f = render::cpu::build_lgh_cpu(vpls, o, &up.lgh().header);
    if (!f.ok()) return false;
    const render::cpu::CpuLgh& a = up.lgh();
    if (std::memcmp(&a.header, &f->header, sizeof(a.header)) != 0 || a.lights.size() != f->lights.size()) return false;
    for (size_t l = 0; l < a.levels.size(); ++l)
        if (a.levels[l].keys != f->levels[l].keys ||
            std::memcmp(a.levels[l].fixed.data(), f->levels[l].fixed.data(), a.levels[l].fixed.size() * sizeof(shared::LghFixed)))
            return false;
    return std::memcmp(a.lights.data(), f->lights.data(), a.lights.size() * sizeof(shared::GridLight)) == 0;
}

rt::Status cpu_part(uint32_t n, int reps, cli::BenchReport& report) {
    std::vector<shared::Vpl> vpls = render::lgh::synthetic_room_vpls(n, 7);
    GL_TRY_ASSIGN(CpuLghUpdater up, CpuLghUpdater::build(vpls));
    rt::Status failed;
    // The rebuild an update replaces: the mirror's fixed-point build of every VPL (on the updater's grid).
    render::cpu::CpuLghOptions fixed;
    fixed.accumulation = render::lgh::Accumulation::fixed64;
    const double rebuild_ms = cli::time_median_ms(reps, [&] {
        auto r = render::cpu::build_lgh_cpu(vpls, fixed, &up.lgh().header);
        if (!r.ok()) failed = r.error();
    });
    GL_TRY(failed);
    const double updater_build_ms = cli::time_median_ms(reps, [&] {
        auto r = CpuLghUpdater::build(vpls);
        if (!r.ok()) failed = r.error();
    });
    GL_TRY(failed);
    report.figure("cpu_rebuild_ms", rebuild_ms);
    report.figure("cpu_updater_build_ms", updater_build_ms);   // the build plus the update's cell and vertex maps
    const uint32_t level1 = up.lgh().header.level[0].count;

    std::mt19937 rng(11);
    const glm::vec3 offset(0.05f, 0.0f, 0.03f);   // 5 cm in a 10 m room
    for (const double fraction : {0.001, 0.01, 0.1}) {
        for (const bool coherent : {true, false}) {
            const size_t count = std::max<size_t>(1, size_t(std::llround(fraction * double(n))));
            const std::vector<size_t> idx = pick(vpls, count, coherent, rng);
            std::vector<shared::Vpl> removed(count), added(count);
            float sign = 1.0f;
            render::cpu::LghUpdateStats last;
            auto step = [&] {
                for (size_t j = 0; j < count; ++j) {
                    removed[j] = vpls[idx[j]];
                    vpls[idx[j]].position += sign * offset;
                    added[j] = vpls[idx[j]];
                }
                sign = -sign;
                auto st = up.update(removed, added, vpls);
                if (!st.ok()) failed = st.error();
                else last = *st;
            };
            const double update_ms = cli::time_median_ms(reps, step);
            GL_TRY(failed);
            if (sign < 0.0f) step();   // an odd number of steps: move them back (untimed)
            GL_TRY(failed);
            const std::string pct = pct_name(fraction);
            const std::string name = std::string(coherent ? "coherent" : "scattered");
            report.figure(rt::str("cpu_update_vs_rebuild_", pct, "_", name), update_ms / rebuild_ms);
            report.rows.push_back(cli::BenchRow{{"device", "cpu"},
                                                {"pattern", name},
                                                {"changed_vpls", double(count)},
                                                {"update_ms", update_ms},
                                                {"rebuild_ms", rebuild_ms},
                                                {"level1_touched", double(last.touched.empty() ? 0 : last.touched[0])},
                                                {"level1_vertices", double(level1)},
                                                {"rebuilt", last.rebuilt ? 1.0 : 0.0},
                                                {"layout_kept", last.layout_kept ? 1.0 : 0.0},
                                                {"equals_fresh_build", same_as_fresh(up, vpls) ? 1.0 : 0.0}});
        }
    }
    report.notes.push_back(rt::str("CPU: synthetic room VPLs (seed 7), ", n, "; fixed point; host wall clock, medians "
                                   "of ", reps, " updates, each moving the changed VPLs 5 cm (and the next back)"));
    return {};
}

// What a GPU storage holds, downloaded: header (less the build's heavy-cell statistics), keys, sums, lights.
struct GpuSnapshot {
    shared::LghHeader header{};
    std::vector<uint32_t> keys;
    std::vector<shared::LghFixed> sums;
    std::vector<shared::GridLight> lights;
};
rt::Result<GpuSnapshot> snapshot(vk::Context& ctx, const lgh::LghStorage& storage) {
    GpuSnapshot s;
    GL_TRY_ASSIGN(s.header, storage.read_header(ctx));
    GL_TRY_ASSIGN(s.keys, storage.read_keys(ctx, s.header));
    GL_TRY_ASSIGN(s.sums, storage.read_fixed(ctx, s.header));
    GL_TRY_ASSIGN(s.lights, storage.read_lights(ctx, s.header));
    s.header = storage.build_light_ranges(s.header, s.lights);
    s.header.heavy_vertices = s.header.heavy_chunks = 0;
    return s;
}
bool same(const GpuSnapshot& a, const GpuSnapshot& b) {
    return std::memcmp(&a.header, &b.header, sizeof(a.header)) == 0 && a.keys == b.keys &&
           a.sums.size() == b.sums.size() &&
           std::memcmp(a.sums.data(), b.sums.data(), a.sums.size() * sizeof(shared::LghFixed)) == 0 &&
           a.lights.size() == b.lights.size() &&
           std::memcmp(a.lights.data(), b.lights.data(), a.lights.size() * sizeof(shared::GridLight)) == 0;
}
double total_ms(const std::vector<render::graph::PassTiming>& t) {
    double ms = 0;
    for (const auto& p : t) ms += p.gpu_ms;
    return ms;
}

rt::Status gpu_part(uint32_t n, int reps, cli::BenchReport& report) {
    GL_TRY_ASSIGN(auto ctx, vk::Context::create({}));
    report.device = ctx->info().describe() + "; CPU mirror (TBB)";
    render::passes::PipelineCache cache(*ctx);
    std::vector<shared::Vpl> vpls = lgh::synthetic_room_vpls(n, 7);
    GL_TRY_ASSIGN(lgh::VplBuffers orig, lgh::upload_vpls(*ctx, vpls, n, n));
    lgh::GpuLghUpdater up(*ctx, cache);
    GL_TRY_ASSIGN(const lgh::LghUpdateRun first, up.build(orig.vpls, orig.count, n));
    (void)first;
    const shared::LghHeader grid = up.header();
    // The rebuild an update replaces: the fixed-point gather build of every VPL on the same grid.
    lgh::LghParams fixed;
    fixed.accumulation = lgh::Accumulation::fixed64;
    lgh::LghGrid given;
    given.mode = lgh::LghGrid::Mode::given;
    given.given = grid;
    lgh::LghStorage fresh_storage;
    lgh::LghRunner runner(*ctx, cache);
    std::vector<double> rebuild, updater_build;
    for (int r = 0; r <= reps; ++r) {
        GL_TRY_ASSIGN(const lgh::LghRun run, runner.build(orig.vpls, orig.count, n, fresh_storage, fixed, given));
        if (r > 0) rebuild.push_back(total_ms(run.timings));
    }
    const double rebuild_ms = cli::median(rebuild);
    report.figure("rebuild_ms", rebuild_ms);
    report.figure("level1_vertices", grid.level[0].count);

    std::mt19937 rng(11);
    const glm::vec3 offset(0.05f, 0.0f, 0.03f);   // 5 cm in a 10 m room
    for (const double fraction : {0.001, 0.01, 0.1}) {
        for (const bool coherent : {true, false}) {
            const size_t count = std::max<size_t>(1, size_t(std::llround(fraction * double(n))));
            const std::vector<size_t> idx = pick(vpls, count, coherent, rng);
            std::vector<shared::Vpl> at_rest(count), moved_set(count), moved_all = vpls;
            for (size_t j = 0; j < count; ++j) {
                at_rest[j] = vpls[idx[j]];
                moved_all[idx[j]].position += offset;
                moved_set[j] = moved_all[idx[j]];
            }
            GL_TRY_ASSIGN(lgh::VplBuffers a, lgh::upload_vpls(*ctx, at_rest, uint32_t(count), uint32_t(count)));
            GL_TRY_ASSIGN(lgh::VplBuffers b, lgh::upload_vpls(*ctx, moved_set, uint32_t(count), uint32_t(count)));
            GL_TRY_ASSIGN(lgh::VplBuffers moved, lgh::upload_vpls(*ctx, moved_all, n, n));
            std::vector<double> ms;
            std::map<std::string, std::vector<double>> passes;
            bool there = false, rebuilt = false;
            uint32_t layout_changes = 0;
            for (int r = 0; r <= reps; ++r) {   // r = 0: warm-up
                const lgh::VplBuffers& removed = there ? b : a;
                const lgh::VplBuffers& added = there ? a : b;
                const lgh::VplBuffers& after = there ? orig : moved;
                GL_TRY_ASSIGN(const lgh::LghUpdateRun run,
                              up.update(removed.vpls, uint32_t(count), added.vpls, uint32_t(count), after.vpls, after.count, n,
                                        true));
                there = !there;
                rebuilt |= run.rebuilt;
                layout_changes += (run.status & lgh::k_update_layout_changed) ? 1 : 0;
                if (r == 0) continue;
                ms.push_back(total_ms(run.timings));
                for (const auto& t : run.timings) {
                    passes[t.name].resize(size_t(r), 0.0);
                    passes[t.name][size_t(r) - 1] += t.gpu_ms;
                }
            }
            // Bit-identical to a fresh build of the VPLs as they are now, on the same grid.
            GL_TRY_ASSIGN(const lgh::LghRun check, runner.build(there ? moved.vpls : orig.vpls, there ? moved.count : orig.count,
                                                                n, fresh_storage, fixed, given));
            (void)check;
            GL_TRY_ASSIGN(const GpuSnapshot s_up, snapshot(*ctx, up.storage()));
            GL_TRY_ASSIGN(const GpuSnapshot s_fresh, snapshot(*ctx, fresh_storage));
            if (there) {   // move them back (untimed), so the next configuration starts from `vpls`
                GL_TRY_ASSIGN(const lgh::LghUpdateRun back,
                              up.update(b.vpls, uint32_t(count), a.vpls, uint32_t(count), orig.vpls, orig.count, n, true));
                rebuilt |= back.rebuilt;
            }
            const double update_ms = cli::median(ms);
            const std::string pct = pct_name(fraction);
            const std::string name = coherent ? "coherent" : "scattered";
            report.figure(rt::str("update_vs_rebuild_", pct, "_", name), update_ms / rebuild_ms);
            cli::BenchRow row{{"device", "gpu"},
                              {"pattern", name},
                              {"changed_vpls", double(count)},
                              {"update_ms", update_ms},
                              {"rebuild_ms", rebuild_ms}};
            for (const auto& [pass, v] : passes) row.emplace_back(pass + "_ms", cli::median(v));
            row.emplace_back("occupancy_changed_updates", double(layout_changes));
            row.emplace_back("updates", double(reps + 1));
            row.emplace_back("rebuilt", rebuilt ? 1.0 : 0.0);
            row.emplace_back("equals_fresh_build", same(s_up, s_fresh) ? 1.0 : 0.0);
            report.rows.push_back(std::move(row));
        }
    }
    report.notes.push_back(rt::str("GPU: synthetic room VPLs (seed 7), ", n, "; fixed point; per-pass frame-graph timings "
                                   "summed, medians of ", reps, " updates (each moving the changed VPLs 5 cm, the next "
                                   "back) after a warm-up; rebuild = the fixed-point gather build on the same grid"));
    return {};
}

// The renderer with lgh.update on and off: one emitter of many moved per frame.
rt::Status frame_part(uint32_t n, uint32_t emitters, int reps, cli::BenchReport& report) {
    GL_TRY_ASSIGN(auto ctx, vk::Context::create({}));
    GL_TRY_ASSIGN(rt::Scene scene, rt::make_builtin_scene("cornell"));
    std::vector<ecs::Entity> lights;
    for (uint32_t i = 0; i < emitters; ++i) {
        const ecs::Entity e = scene.registry.create();
        ecs::Transform tr;
        const float a = 6.2831853f * float(i) / float(emitters);
        tr.position = glm::vec3(0.278f + 0.18f * std::cos(a), 0.3f + 0.15f * float(i % 5) / 5.0f, 0.28f + 0.18f * std::sin(a));
        scene.registry.emplace<ecs::Transform>(e, tr);
        scene.registry.emplace<ecs::PointLight>(e, ecs::PointLight{glm::vec3(0.02f), 0.0f, 0.0f});
        scene.registry.emplace<ecs::VplEmitter>(e, ecs::VplEmitter{.light = ecs::null, .path_budget = 1024,
                                                                  .max_bounces = 3, .seed = 100 + i});
        lights.push_back(e);
    }
    struct Run {
        render::Extractor ex;
        std::unique_ptr<render::GpuRenderer> gpu;
        std::vector<double> ms, lgh_ms;   // VPL + LGH passes, LGH passes alone
        std::vector<std::map<std::string, double>> pass_ms;   // per frame: each LGH pass that ran
        double regenerated = 0, updated = 0;
    };
    Run runs[2];   // 0: lgh.update=on, 1: off
    for (int k = 0; k < 2; ++k) {
        GL_TRY_ASSIGN(runs[k].gpu, render::GpuRenderer::create(*ctx));
    }
    render::FrameRequest fr;
    for (int frame = 0; frame <= reps + 1; ++frame) {   // frames 0 and 1: first build, warm-up
        if (frame > 0) {   // one light moves a little (back and forth)
            ecs::Transform tr = scene.registry.get<ecs::Transform>(lights[size_t(frame) % lights.size()]);
            tr.position.x += (frame % 2 ? 0.01f : -0.01f);
            scene.registry.replace<ecs::Transform>(lights[size_t(frame) % lights.size()], tr);
        }
        for (int k = 0; k < 2; ++k) {
            render::ExtractRequest req;
            req.width = 160;
            req.height = 90;
            req.frame = uint64_t(frame);
            GL_TRY(req.overrides.set("gi", "lgh"));
            GL_TRY(req.overrides.set("lgh.shadows", "off"));
            GL_TRY(req.overrides.set("lgh.deterministic", "on"));
            GL_TRY(req.overrides.set("lgh.update", k == 0 ? "on" : "off"));
            GL_TRY(req.overrides.set("vpl.count", cli::cornell_vpl_slots(double(n))));
            GL_TRY_ASSIGN(const render::FrameSnapshot snap, runs[k].ex.extract(scene, req));
            GL_TRY_ASSIGN(const render::FrameOutputs out, runs[k].gpu->render(snap, fr));
            if (frame < 2) continue;
            double ms = 0, lgh_ms = 0;
            for (const auto& p : out.passes) {
                // (the splat's passes, lgh-splat*, are the same in both: left out)
                if (p.name.rfind("lgh-splat", 0) == 0) continue;
                if (p.name.rfind("vpl-", 0) == 0 || p.name.rfind("lgh-", 0) == 0) ms += p.gpu_ms;
                if (p.name.rfind("lgh-", 0) == 0) lgh_ms += p.gpu_ms;
            }
            runs[k].ms.push_back(ms);
            runs[k].lgh_ms.push_back(lgh_ms);
            std::map<std::string, double>& frame_pass = runs[k].pass_ms.emplace_back();
            for (const auto& p : out.passes)
                if (p.name.rfind("lgh-", 0) == 0 && p.name.rfind("lgh-splat", 0) != 0) frame_pass[p.name] += p.gpu_ms;
            runs[k].regenerated += out.counters.at("vpl.regenerated_emitters");
            runs[k].updated += out.counters.at("lgh.updated");
        }
    }
    const double on = cli::median(runs[0].ms), off = cli::median(runs[1].ms);
    report.figure("frame_vpl_lgh_ms_update", on);
    report.figure("frame_vpl_lgh_ms_rebuild", off);
    report.figure("frame_update_vs_rebuild", on / off);
    // The LGH's share alone: the update of one emitter's VPLs against the rebuild of all (with one emitter of 100,
    // 1 % of the VPLs changed, spread over the room as a light's bounces are).
    report.figure("frame_lgh_update_vs_rebuild", cli::median(runs[0].lgh_ms) / cli::median(runs[1].lgh_ms));
    for (int k = 0; k < 2; ++k) {
        cli::BenchRow row{{"device", "gpu frame"},
                          {"lgh.update", k == 0 ? "on" : "off"},
                          {"emitters", double(emitters)},
                          {"vpl_lgh_ms", cli::median(runs[k].ms)},
                          {"lgh_ms", cli::median(runs[k].lgh_ms)},
                          {"regenerated_emitters_per_frame", runs[k].regenerated / double(reps)},
                          {"updated_frames", runs[k].updated}};
        std::map<std::string, std::vector<double>> per_pass;   // medians over the frames, 0 where a pass did not run
        for (const auto& frame_pass : runs[k].pass_ms)
            for (const auto& [name, t] : frame_pass) per_pass[name];
        for (auto& [name, v] : per_pass)
            for (const auto& frame_pass : runs[k].pass_ms) v.push_back(frame_pass.count(name) ? frame_pass.at(name) : 0.0);
        for (const auto& [name, v] : per_pass) row.emplace_back(name + "_ms", cli::median(v));
        report.rows.push_back(std::move(row));
    }
    report.notes.push_back(rt::str("frame: cornell at 160x90 with ", emitters, " point-light emitters sharing vpl.count ",
                                   n, ", lgh.shadows off, one light moved 1 cm per frame; the vpl-* and lgh-* passes "
                                   "(less the splat) per frame, medians of ", reps, " frames after two"));
    return {};
}

rt::Status bench_lgh_update(const cli::BenchArgs& args, cli::BenchReport& report) {
    const uint32_t n = args.settings.is_set("vpl.count") ? uint32_t(args.settings.integer("vpl.count"))
                                                          : (args.quick ? 100000u : 1000000u);
    if (n < 1000) return rt::Error{rt::str("bench lgh-update: vpl.count ", n, " (at least 1000)")};
    const int reps = std::max(1, args.repetitions);
    GL_TRY(gpu_part(n, reps, report));
    GL_TRY(frame_part(n, args.quick ? 10u : 100u, reps, report));
    GL_TRY(cpu_part(n, reps, report));
    return {};
}

GL_REGISTER_BENCH("lgh-update", "dynamic LGH update vs rebuild on the GPU and the CPU mirror, 0.1/1/10 % of 1M VPLs "
                                "changed, coherent and scattered (issue D1)",
                  bench_lgh_update);

}  // namespace
