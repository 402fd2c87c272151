// `gridlight bench lgh-update` (issue D1): the dynamic LGH update against a full rebuild, on the CPU mirror
// (render/cpu/lgh_update.h, TBB; the GPU update is not built yet). Synthetic room VPLs (render/lgh/synthetic.h,
// seed 7), 1M of them (--quick: 100K; --set vpl.count=N another count); 0.1 %, 1 % and 10 % of them changed in
// two patterns, in one run:
//   coherent   the VPLs nearest to one point (the bounces of one moving light among many), moved 5 cm;
//   scattered  VPLs drawn at random over the room, moved 5 cm.
// Each timed update moves its VPLs and the next moves them back, so every repetition starts from the same set.
// Times: medians of --reps after a warm-up, host wall clock. Figures: cpu_update_vs_rebuild_<p>_<pattern> =
// update time / rebuild time (the rebuild: the mirror's fixed-point build of the same VPLs on the same grid; the
// updater's own first build, which also fills its maps, beside it), the level-1 vertices the
// update touched, whether it kept the arrays' layout, and that the result equals a fresh build bit for bit.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "render/cpu/lgh_update.h"
#include "render/lgh/synthetic.h"
#include "runtime/cli/bench/bench.h"

namespace {

using render::cpu::CpuLghUpdater;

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

rt::Status bench_lgh_update(const cli::BenchArgs& args, cli::BenchReport& report) {
    report.device = "CPU mirror (TBB)";
    const uint32_t n = args.settings.is_set("vpl.count") ? uint32_t(args.settings.integer("vpl.count"))
                                                          : (args.quick ? 100000u : 1000000u);
    const int reps = std::max(1, args.repetitions);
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
            const std::string pct = fraction == 0.001 ? "0.1pct" : fraction == 0.01 ? "1pct" : "10pct";
            const std::string name = std::string(coherent ? "coherent" : "scattered");
            report.figure(rt::str("cpu_update_vs_rebuild_", pct, "_", name), update_ms / rebuild_ms);
            report.rows.push_back(cli::BenchRow{{"pattern", name},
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
    report.notes.push_back(rt::str("synthetic room VPLs (seed 7), ", n, "; fixed point; CPU mirror of the update (the GPU "
                                   "update of issue D1 is not built); host wall clock, medians of ", reps,
                                   " updates, each moving the changed VPLs 5 cm (and the next back)"));
    return {};
}

GL_REGISTER_BENCH("lgh-update", "dynamic LGH update vs rebuild on the CPU mirror, 0.1/1/10 % of 1M VPLs changed, "
                                "coherent and scattered (issue D1)",
                  bench_lgh_update);

}  // namespace
