// Determinism (issue R1): the same scene, settings and seeds rendered twice give bit-identical outputs.
//   - two separate renderer instances (and two separate scene/extractor instances) render frame 0 of the arena;
//   - two independent runs of the animated arena sequence (lights, ball and camera moving, temporal filter on
//     from frame 1) render frames 0..N; frame N's stage outputs and every frame's final image are compared;
// on the GPU path (under the validation layer) and on the CPU mirror. Every stage output is compared in the
// order the passes write it, so a difference is attributed to the first stage that has it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <functional>
#include <memory>

#include "render/cpu/cpu_renderer.h"
#include "render/gpu_renderer.h"
#include "shared/vpl.h"
#include "tests/reliability/arena_sequence.h"
#include "tests/reliability/stage_diff.h"
#include "tests/support/gpu_test.h"

namespace {

using RenderFn = std::function<rt::Result<render::FrameOutputs>(const render::FrameSnapshot&, const render::FrameRequest&)>;

// The stage outputs of the arena frame (the sun emits VPLs: every indirect stage runs), in pass order.
std::vector<std::string> gpu_stages(bool temporal) {
    std::vector<std::string> s = {"gbuffer.ids", "gbuffer.position", "gbuffer.normal", "gbuffer.albedo", "gbuffer.motion",
                                  "direct", "vpls", "lgh.header", "lgh.lights", "indirect.unshadowed", "shadow.slots",
                                  "shadow.sums.0", "shadow.s", "shadow.u"};
    if (temporal) s.insert(s.end(), {"temporal.s", "temporal.u", "temporal.state"});
    s.insert(s.end(), {"indirect", "final"});
    return s;
}
std::vector<std::string> cpu_stages(bool temporal) {
    std::vector<std::string> s = {"gbuffer.ids", "gbuffer.position", "gbuffer.normal", "gbuffer.albedo", "gbuffer.motion",
                                  "direct", "vpls", "indirect.unshadowed", "shadow.s", "shadow.u"};
    if (temporal) s.insert(s.end(), {"temporal.s", "temporal.u", "temporal.state"});
    s.insert(s.end(), {"indirect", "final"});
    return s;
}
// What to ask the renderer for: the stage names, "lgh" standing for the hierarchy's header and lights.
std::vector<std::string> exports_of(const std::vector<std::string>& stages) {
    std::vector<std::string> e;
    for (const std::string& s : stages) {
        if (s == "final") continue;
        if (s == "lgh.header") {
            e.push_back("lgh");
            continue;
        }
        if (s == "lgh.lights") continue;
        e.push_back(s);
    }
    return e;
}

reliability::ArenaConfig arena_config(const std::vector<std::pair<std::string, std::string>>& extra = {}) {
    reliability::ArenaConfig cfg;
    cfg.width = cfg.height = 64;
    cfg.sun_vpl_paths = 512;
    cfg.sun_vpl_bounces = 2;
    cfg.settings = reliability::sequence_settings();
    for (const auto& [k, v] : extra) {
        auto st = cfg.settings.set(k, v);
        EXPECT_TRUE(st) << st.error().message;
    }
    return cfg;
}

struct FrameRun {
    std::vector<render::FrameOutputs> frames;   // all frames' outputs (stage exports on the last only)
};

// Frames 0..last of a fresh arena sequence through `render`; the last frame exports `stages`.
FrameRun run_sequence(const RenderFn& render, uint64_t last, const std::vector<std::string>& stages,
                      const reliability::ArenaConfig& config = arena_config()) {
    FrameRun run;
    auto seq = reliability::ArenaSequence::create(config);
    if (!seq) {
        ADD_FAILURE() << seq.error().message;
        return run;
    }
    for (uint64_t i = 0; i <= last; ++i) {
        auto snap = (*seq)->snapshot(i);
        if (!snap) {
            ADD_FAILURE() << "frame " << i << ": " << snap.error().message;
            return {};
        }
        render::FrameRequest req;
        if (i == last) req.exports = exports_of(stages);
        auto out = render(*snap, req);
        if (!out) {
            ADD_FAILURE() << "frame " << i << ": " << out.error().message;
            return {};
        }
        run.frames.push_back(std::move(*out));
    }
    return run;
}

// Compares two runs: every frame's final image, then the last frame stage by stage. Returns the diffs.
std::vector<reliability::StageDiff> compare_runs(const char* what, const FrameRun& a, const FrameRun& b,
                                                 const std::vector<std::string>& stages) {
    EXPECT_EQ(a.frames.size(), b.frames.size());
    if (a.frames.empty() || a.frames.size() != b.frames.size()) return {};
    for (size_t i = 0; i + 1 < a.frames.size(); ++i) {
        const auto d = reliability::diff_stages(a.frames[i], b.frames[i], {"final"});
        EXPECT_TRUE(d[0].identical()) << what << " frame " << i << ": " << d[0].describe();
    }
    std::vector<reliability::StageDiff> diffs = reliability::diff_stages(a.frames.back(), b.frames.back(), stages);
    for (const auto& d : diffs) std::printf("determinism %s: %s\n", what, d.describe().c_str());
    const auto& va = a.frames.back().buffers, &vb = b.frames.back().buffers;
    if (va.count("vpls") && vb.count("vpls"))
        std::printf("determinism %s: vpls the same set in any order: %s\n", what,
                    reliability::same_records_any_order(va.at("vpls"), vb.at("vpls"), sizeof(shared::Vpl)) ? "yes" : "no");
    return diffs;
}

void expect_identical(const std::vector<reliability::StageDiff>& diffs, const char* what) {
    for (const auto& d : diffs) EXPECT_TRUE(d.identical()) << what << ": " << d.describe();
}

constexpr uint64_t k_sequence_last = 8;   // frames 0..8: the temporal filter has 8 frames of history

class DeterminismGpuTest : public test::GpuTest {
protected:
    RenderFn renderer_fn(std::unique_ptr<render::GpuRenderer>& holder) {
        auto r = render::GpuRenderer::create(ctx());
        EXPECT_TRUE(r) << r.error().message;
        if (r) holder = std::move(*r);
        render::GpuRenderer* p = holder.get();
        return [p](const render::FrameSnapshot& s, const render::FrameRequest& q) { return p->render(s, q); };
    }
};

TEST_F(DeterminismGpuTest, TwoRenderersGiveTheSameFrame) {
    std::unique_ptr<render::GpuRenderer> r1, r2;
    const RenderFn f1 = renderer_fn(r1), f2 = renderer_fn(r2);
    ASSERT_TRUE(r1 && r2);
    const auto stages = gpu_stages(false);
    const FrameRun a = run_sequence(f1, 0, stages), b = run_sequence(f2, 0, stages);
    expect_identical(compare_runs("gpu two renderers, frame 0", a, b, stages), "gpu frame 0");
}

TEST_F(DeterminismGpuTest, AnimatedSequenceFrameNIsTheSameTwice) {
    std::unique_ptr<render::GpuRenderer> r1, r2;
    const RenderFn f1 = renderer_fn(r1), f2 = renderer_fn(r2);
    ASSERT_TRUE(r1 && r2);
    const auto stages = gpu_stages(true);
    const FrameRun a = run_sequence(f1, k_sequence_last, stages);
    const FrameRun b = run_sequence(f2, k_sequence_last, stages);
    expect_identical(compare_runs("gpu sequence, frame 8", a, b, stages), "gpu sequence frame 8");
}

RenderFn cpu_fn(std::unique_ptr<render::cpu::CpuRenderer>& holder) {
    holder = std::make_unique<render::cpu::CpuRenderer>();
    render::cpu::CpuRenderer* p = holder.get();
    return [p](const render::FrameSnapshot& s, const render::FrameRequest& q) { return p->render(s, q); };
}

TEST(DeterminismCpuTest, TwoRenderersGiveTheSameFrame) {
    std::unique_ptr<render::cpu::CpuRenderer> r1, r2;
    const RenderFn f1 = cpu_fn(r1), f2 = cpu_fn(r2);
    const auto stages = cpu_stages(false);
    const FrameRun a = run_sequence(f1, 0, stages), b = run_sequence(f2, 0, stages);
    expect_identical(compare_runs("cpu two renderers, frame 0", a, b, stages), "cpu frame 0");
}

TEST(DeterminismCpuTest, AnimatedSequenceFrameNIsTheSameTwice) {
    std::unique_ptr<render::cpu::CpuRenderer> r1, r2;
    const RenderFn f1 = cpu_fn(r1), f2 = cpu_fn(r2);
    const auto stages = cpu_stages(true);
    const FrameRun a = run_sequence(f1, k_sequence_last, stages);
    const FrameRun b = run_sequence(f2, k_sequence_last, stages);
    expect_identical(compare_runs("cpu sequence, frame 8", a, b, stages), "cpu sequence frame 8");
}

}  // namespace

// Variants of the GPU frame that take other code paths: interleaved sampling, many VPLs (the sort and the gather
// over many cells and threads), the scatter-all LGH build (native float atomics) and the fixed-point build.
//
// The one pass whose determinism Vulkan does not promise is lgh-scatter-all-<l> with float sums (lgh.build =
// scatter-all, lgh.deterministic off): float atomicAdd from concurrent invocations sums in whatever order they
// land. On lavapipe it has come out bit-identical in every run measured (20K VPL slots: every run of this test;
// 200K slots: 3 repeats of 2 x 4 frames), so the test asserts bit-identity for it too; should a driver reorder the
// sums, the variant still requires identical inputs (everything before the build) and grid lights within a
// relative 1e-3 of each other (float reassociation), names the pass, and leaves the stages after it unchecked
// (they follow from a slightly different hierarchy). The default gather build and the fixed-point build have no
// float atomics and must be bit-identical.
struct Variant {
    const char* name;
    std::vector<std::pair<std::string, std::string>> settings;
};

class DeterminismGpuVariantTest : public test::GpuTest, public ::testing::WithParamInterface<Variant> {};

TEST_P(DeterminismGpuVariantTest, AnimatedSequenceFrameNIsTheSameTwice) {
    const Variant& v = GetParam();
    const reliability::ArenaConfig cfg = arena_config(v.settings);
    std::vector<reliability::StageDiff> diffs;
    {
        auto r1 = render::GpuRenderer::create(ctx());
        auto r2 = render::GpuRenderer::create(ctx());
        ASSERT_TRUE(r1 && r2);
        const auto stages = gpu_stages(true);
        auto f1 = [&](const render::FrameSnapshot& s, const render::FrameRequest& q) { return (*r1)->render(s, q); };
        auto f2 = [&](const render::FrameSnapshot& s, const render::FrameRequest& q) { return (*r2)->render(s, q); };
        const FrameRun a = run_sequence(f1, 3, stages, cfg), b = run_sequence(f2, 3, stages, cfg);
        diffs = compare_runs(rt::str("gpu ", v.name, ", frame 3").c_str(), a, b, stages);
    }
    const bool float_atomics = std::string(v.name) == "scatterall";
    auto lights = std::find_if(diffs.begin(), diffs.end(), [](const auto& d) { return d.name == "lgh.lights"; });
    if (float_atomics && lights != diffs.end() && lights->present && lights->same_size && !lights->identical()) {
        std::printf("determinism %s: lgh-scatter-all (float atomics) summed in another order: %s\n", v.name,
                    lights->describe().c_str());
        EXPECT_LE(lights->max_rel, 1e-3) << lights->describe();
        diffs.erase(lights, diffs.end());   // the stages from the build on follow from a different hierarchy
    }
    expect_identical(diffs, v.name);
}

INSTANTIATE_TEST_SUITE_P(
    Settings, DeterminismGpuVariantTest,
    ::testing::Values(Variant{"interleave2", {{"interleave", "2"}}},
                      Variant{"vpls20k", {{"vpl.count", "20000"}}},
                      Variant{"scatterall", {{"lgh.build", "scatter-all"}, {"vpl.count", "20000"}}},
                      Variant{"fixedpoint", {{"lgh.deterministic", "on"}, {"vpl.count", "20000"}}}),
    [](const ::testing::TestParamInfo<Variant>& i) { return std::string(i.param.name); });
