// Temporal filtering (issue L6): variance falls with frames on a static scene (against the pipeline's own
// converged mean), a camera pan keeps most history and none from surfaces that were not visible, a moving occluder
// leaves no history on the pixels it uncovers, a moved light leaves no ghost, the GPU pass equals its CPU mirror
// fed the same inputs, and temporal = off runs nothing of it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <optional>

#include "ecs/components/camera.h"
#include "ecs/components/transform.h"
#include "render/cpu/cpu_temporal.h"
#include "render/passes/temporal.h"
#include "runtime/scene/builtin_scenes.h"
#include "tests/support/gpu_test.h"
#include "tests/support/render_test.h"

namespace {

using test::GpuTest;

// Frames in the reference means: 64 in CI (the mean's own variance is then 1/64 of a frame's, well under the
// errors compared); GRIDLIGHT_TEMPORAL_REFERENCE_FRAMES=256 runs the 256.
int reference_frames() {
    const char* v = std::getenv("GRIDLIGHT_TEMPORAL_REFERENCE_FRAMES");
    return v ? std::max(8, std::atoi(v)) : 64;
}

rt::Settings settings(bool temporal) {
    rt::Settings s;
    EXPECT_TRUE(s.set("gi", "lgh").ok());
    EXPECT_TRUE(s.set("vpl.count", "16130").ok());
    EXPECT_TRUE(s.set("temporal", temporal ? "on" : "off").ok());
    return s;
}

ecs::Entity named(rt::Scene& scene, const std::string& name) {
    for (auto [e, n] : scene.registry.view<rt::Name>().each())
        if (n.value == name) return e;
    ADD_FAILURE() << "no entity " << name;
    return ecs::null;
}

ecs::Entity camera_of(rt::Scene& scene) {
    for (auto [e, c] : scene.registry.view<ecs::Camera>().each()) return e;
    ADD_FAILURE() << "no camera";
    return ecs::null;
}

// A frame sequence of one scene: one extractor and one renderer across frames, as a game loop has.
class Sequence {
public:
    // `first_frame`: the frame index the sequence starts at (the shadow samples' seeds follow the frame index; the
    // VPLs do not, so sequences started at different frames are independent runs of the same lighting).
    Sequence(render::vk::Context& ctx, int w, int h, rt::Settings s, uint64_t first_frame = 0)
        : w_(w), h_(h), settings_(std::move(s)), frame_(first_frame) {
        auto scene = rt::make_builtin_scene("cornell");
        EXPECT_TRUE(scene.ok());
        scene_ = std::move(*scene);
        auto gpu = render::GpuRenderer::create(ctx);
        EXPECT_TRUE(gpu.ok());
        gpu_ = std::move(*gpu);
    }
    rt::Scene& scene() { return scene_; }
    const render::FrameSnapshot& snapshot() const { return snap_; }
    void set(const std::string& key, const std::string& value) { EXPECT_TRUE(settings_.set(key, value).ok()); }

    render::FrameOutputs next(std::vector<std::string> exports = {}) {
        render::ExtractRequest r;
        r.width = w_;
        r.height = h_;
        r.frame = frame_;
        r.time = double(frame_) / 30.0;
        r.overrides = settings_;
        auto snap = extractor_.extract(scene_, r);
        EXPECT_TRUE(snap.ok()) << snap.error().message;
        snap_ = *snap;
        render::FrameRequest req;
        req.exports = std::move(exports);
        auto out = gpu_->render(snap_, req);
        EXPECT_TRUE(out.ok()) << out.error().message;
        ++frame_;
        return out ? std::move(*out) : render::FrameOutputs{};
    }

private:
    int w_, h_;
    rt::Settings settings_;
    rt::Scene scene_;
    render::Extractor extractor_;
    std::unique_ptr<render::GpuRenderer> gpu_;
    render::FrameSnapshot snap_;
    uint64_t frame_;
};

std::vector<uint8_t> geometry_mask(const rt::Image& ids) {
    std::vector<uint8_t> m(size_t(ids.width) * ids.height);
    for (size_t p = 0; p < m.size(); ++p) m[p] = ids.rgba[p * 4] > 0.0f;
    return m;
}

void accumulate(rt::Image& sum, const rt::Image& im) {
    if (sum.rgba.empty()) sum = rt::Image(im.width, im.height);
    for (size_t i = 0; i < im.rgba.size(); ++i) sum.rgba[i] += im.rgba[i];
}

rt::Image scaled(rt::Image im, float k) {
    for (float& v : im.rgba) v *= k;
    return im;
}

void move_light(rt::Scene& scene, glm::vec3 offset) {
    scene.registry.patch<ecs::Transform>(named(scene, "ceiling-light"), [&](ecs::Transform& t) { t.position += offset; });
}

constexpr int k_small = 32;   // the statistical tests' image size
const glm::vec3 k_light_offset(0.12f, 0.0f, 0.08f);

// The pipeline's own converged mean with the light moved by k_light_offset (temporal off, independent seeds: the
// frame index varies the shadow samples), shared by the variance and the moved-light tests.
class TemporalStatistics : public GpuTest {
protected:
    static const rt::Image& reference(render::vk::Context& ctx) {
        static rt::Image mean;
        if (!mean.rgba.empty()) return mean;
        Sequence seq(ctx, k_small, k_small, settings(false));
        move_light(seq.scene(), k_light_offset);
        const int n = reference_frames();
        rt::Image sum;
        for (int f = 0; f < n; ++f) accumulate(sum, seq.next({"indirect"}).images.at("indirect"));
        mean = scaled(sum, 1.0f / float(n));
        return mean;
    }
    static const rt::Image& ids(render::vk::Context& ctx) {
        static rt::Image im;
        if (im.rgba.empty()) {
            Sequence seq(ctx, k_small, k_small, settings(false));
            im = seq.next({"gbuffer.ids"}).images.at("gbuffer.ids");
        }
        return im;
    }
};

// Static scene: the error against the converged mean falls with frames; at 16 frames it is at most half the
// single-frame error (temporal off; the mean of 4 frames' errors, each frame's error being itself noisy). With
// temporal.indirect the same holds, and accumulating the final indirect on top lowers the 16-frame error further.
class TemporalVariance : public TemporalStatistics {
protected:
    double single_frame_error() {
        static double single = -1;
        if (single >= 0) return single;
        Sequence off(ctx(), k_small, k_small, settings(false));
        move_light(off.scene(), k_light_offset);
        const std::vector<uint8_t> mask = geometry_mask(ids(ctx()));
        single = 0;
        for (int f = 0; f < 4; ++f)
            single += test::masked_relmse(off.next({"indirect"}).images.at("indirect"), reference(ctx()), mask) / 4;
        return single;
    }
    // The error of each of 16 frames with temporal on (and temporal.indirect as given).
    std::vector<double> errors(bool indirect, const char* label) {
        const rt::Image& ref = reference(ctx());
        const std::vector<uint8_t> mask = geometry_mask(ids(ctx()));
        rt::Settings s = settings(true);
        EXPECT_TRUE(s.set("temporal.indirect", indirect ? "on" : "off").ok());
        Sequence seq(ctx(), k_small, k_small, s);
        move_light(seq.scene(), k_light_offset);
        std::vector<double> err;
        for (int f = 0; f < 16; ++f) err.push_back(test::masked_relmse(seq.next({"indirect"}).images.at("indirect"), ref, mask));
        std::string trace = "single frame " + std::to_string(single_frame_error()) + "; temporal:";
        for (double e : err) trace += " " + std::to_string(e);
        RecordProperty(label, trace);
        std::printf("%s: %s\n", label, trace.c_str());
        const double single = single_frame_error();
        EXPECT_LT(err[3], single) << trace;
        EXPECT_LT(err[15], err[3]) << trace;
        EXPECT_LE(err[15], 0.5 * single) << trace;
        return err;
    }
};

TEST_F(TemporalVariance, FallsWithFrames) { errors(false, "relmse_by_frame"); }

TEST_F(TemporalVariance, FallsFurtherWithTheFinalIndirectAccumulated) {
    const std::vector<double> su_only = errors(false, "relmse_by_frame");
    const std::vector<double> with_indirect = errors(true, "relmse_by_frame_indirect");
    EXPECT_LT(with_indirect[15], su_only[15]);
}

// Light moved at frame 8: no ghost of the old lighting. By frame 12 the error against the new reference is within
// 1.5x the steady state's (frames 20 to 23, the history long since at its cap); and it is within 1.5x that of a
// sequence that had the light there from the start, at its frame 4 (the same history length), so what the reset
// leaves is no worse than a cold start. One frame's error is itself noisy (about 25 % from frame to frame here):
// each figure is the mean over 4 independent runs (sequences started 1000 frames apart).
struct MovedLight {
    double e7 = 0, e12 = 0, steady = 0, cold = 0;
    std::string text() const {
        return "frame 7 " + std::to_string(e7) + ", frame 12 " + std::to_string(e12) + ", frames 20-23 " +
               std::to_string(steady) + ", cold start frame 4 " + std::to_string(cold);
    }
};

MovedLight moved_light(render::vk::Context& ctx, const rt::Image& ref, const std::vector<uint8_t>& mask, bool indirect) {
    rt::Settings s = settings(true);
    EXPECT_TRUE(s.set("temporal.indirect", indirect ? "on" : "off").ok());
    constexpr int runs = 4;
    MovedLight m;
    for (int r = 0; r < runs; ++r) {
        const uint64_t first = 1000u * uint64_t(r + 1);
        Sequence cold(ctx, k_small, k_small, s, first);
        move_light(cold.scene(), k_light_offset);
        for (int f = 0; f < 5; ++f) {
            const double e = test::masked_relmse(cold.next({"indirect"}).images.at("indirect"), ref, mask);
            if (f == 4) m.cold += e / runs;
        }
        Sequence seq(ctx, k_small, k_small, s, first);
        for (int f = 0; f < 24; ++f) {
            if (f == 8) move_light(seq.scene(), k_light_offset);
            const double e = test::masked_relmse(seq.next({"indirect"}).images.at("indirect"), ref, mask);
            if (f == 7) m.e7 += e / runs;
            if (f == 12) m.e12 += e / runs;
            if (f >= 20) m.steady += e / (4 * runs);
        }
    }
    std::printf("moved light%s: %s\n", indirect ? " (temporal.indirect)" : "", m.text().c_str());
    EXPECT_GT(m.e7, 10.0 * m.e12) << "the move must change the image for the test to mean anything: " << m.text();
    return m;
}

class TemporalMovedLight : public TemporalStatistics {
protected:
    const MovedLight& shadow_terms_only() {
        static std::optional<MovedLight> m;
        if (!m) m = moved_light(ctx(), reference(ctx()), geometry_mask(ids(ctx())), false);
        return *m;
    }
};

TEST_F(TemporalMovedLight, LeavesNoGhost) {
    const MovedLight& m = shadow_terms_only();
    RecordProperty("relmse", m.text());
    EXPECT_LE(m.e12, 1.5 * m.steady) << m.text();
    EXPECT_LE(m.e12, 1.5 * m.cold) << m.text();
}

// temporal.indirect: its steady state is lower (the final indirect averages more frames), so 4 frames after the
// reset cannot be within 1.5x of it; what must hold is no ghost (within 1.5x of a cold start with the option) and a
// recovery no slower than without the option (within 1.5x of the S and U filter's own steady state).
TEST_F(TemporalMovedLight, LeavesNoGhostInTheAccumulatedIndirect) {
    const MovedLight& su = shadow_terms_only();
    const MovedLight m = moved_light(ctx(), reference(ctx()), geometry_mask(ids(ctx())), true);
    RecordProperty("relmse_indirect", m.text());
    EXPECT_LE(m.e12, 1.5 * m.cold) << m.text();
    EXPECT_LE(m.e12, 1.5 * su.steady) << m.text() << "; without the option: " << su.text();
    EXPECT_LT(m.steady, su.steady) << m.text() << "; without the option: " << su.text();
}

// Per pixel, where the surface was last frame (nearest pixel), or (-1, -1) off screen.
glm::ivec2 previous_pixel(const rt::Image& motion, int x, int y) {
    const float* m = motion.pixel(x, y);
    const glm::ivec2 q(int(std::floor(float(x) + 0.5f + m[0])), int(std::floor(float(y) + 0.5f + m[1])));
    if (q.x < 0 || q.y < 0 || q.x >= motion.width || q.y >= motion.height) return {-1, -1};
    return q;
}

struct HistoryCheck {
    size_t geometry = 0, kept = 0, kept_from_other_surface = 0, uncovered = 0, uncovered_kept = 0;
};

// Which pixels kept history (state length > 1) and whether the surface they kept it from (last frame's id at the
// reprojected pixel) is theirs; `occluder` (instance + 1, 0 = none): pixels it covered last frame and no longer does.
HistoryCheck check_history(const render::FrameOutputs& prev, const render::FrameOutputs& cur, float occluder) {
    const rt::Image& state = cur.images.at("temporal.state");
    const rt::Image& ids = cur.images.at("gbuffer.ids");
    const rt::Image& motion = cur.images.at("gbuffer.motion");
    const rt::Image& prev_ids = prev.images.at("gbuffer.ids");
    HistoryCheck c;
    for (int y = 0; y < ids.height; ++y)
        for (int x = 0; x < ids.width; ++x) {
            const float id = ids.pixel(x, y)[0];
            if (id == 0.0f) continue;
            ++c.geometry;
            const bool kept = state.pixel(x, y)[1] > 1.0f;
            c.kept += kept;
            const glm::ivec2 q = previous_pixel(motion, x, y);
            const float was = q.x < 0 ? 0.0f : prev_ids.pixel(q.x, q.y)[0];
            if (kept && was != id) ++c.kept_from_other_surface;
            if (occluder != 0.0f && was == occluder && id != occluder) {
                ++c.uncovered;
                c.uncovered_kept += kept;
            }
        }
    return c;
}

const std::vector<std::string> k_motion_exports = {"gbuffer.ids", "gbuffer.motion", "temporal.state", "indirect"};

void turn_camera(rt::Scene& scene, float degrees) {
    scene.registry.patch<ecs::Transform>(camera_of(scene), [&](ecs::Transform& t) {
        t.rotation = glm::angleAxis(glm::radians(degrees), glm::vec3(0, 1, 0)) * t.rotation;
    });
}

class TemporalMotion : public GpuTest {};

// Camera pan over static geometry: >= 80 % of the surface pixels keep their history, none from another surface.
TEST_F(TemporalMotion, CameraPanKeepsHistoryOnlyFromTheSameSurface) {
    Sequence seq(ctx(), 48, 48, settings(true));
    render::FrameOutputs prev = seq.next(k_motion_exports);
    for (int f = 1; f < 6; ++f) {
        turn_camera(seq.scene(), 1.0f);
        render::FrameOutputs cur = seq.next(k_motion_exports);
        const HistoryCheck c = check_history(prev, cur, 0.0f);
        EXPECT_GE(double(c.kept), 0.8 * double(c.geometry)) << "frame " << f;
        EXPECT_EQ(c.kept_from_other_surface, 0u) << "frame " << f;
        prev = std::move(cur);
    }
}

// A rigid occluder (the tall block) moving across the view: the pixels it uncovers take no history from it.
TEST_F(TemporalMotion, UncoveredPixelsTakeNoHistoryFromTheOccluder) {
    Sequence seq(ctx(), 48, 48, settings(true));
    const ecs::Entity block = named(seq.scene(), "tall-block");
    render::FrameOutputs prev = seq.next(k_motion_exports);
    float occluder = 0.0f;   // the block's instance + 1, as the G-buffer's ids carry it
    for (size_t i = 0; i < seq.snapshot().instances.size(); ++i)
        if (seq.snapshot().instances[i].entity == ecs::to_integral(block)) occluder = float(i + 1);
    ASSERT_NE(occluder, 0.0f);
    size_t uncovered = 0;
    for (int f = 1; f < 6; ++f) {
        seq.scene().registry.patch<ecs::Transform>(block, [](ecs::Transform& t) { t.position.x -= 0.03f; });
        render::FrameOutputs cur = seq.next(k_motion_exports);
        const HistoryCheck c = check_history(prev, cur, occluder);
        EXPECT_EQ(c.uncovered_kept, 0u) << "frame " << f << ": " << c.uncovered << " uncovered";
        EXPECT_EQ(c.kept_from_other_surface, 0u) << "frame " << f;
        EXPECT_GE(double(c.kept), 0.5 * double(c.geometry)) << "frame " << f;
        uncovered += c.uncovered;
        prev = std::move(cur);
    }
    EXPECT_GT(uncovered, 20u) << "the block must uncover pixels for the test to mean anything";
}

// temporal.indirect with the occluder moving: wherever the shadow history restarts (length 1: uncovered,
// disoccluded) the final indirect is this frame's denoised value exactly (its own length, alpha, 1), and the
// uncovered pixels are among them; elsewhere, once S and U run at their cap, it accumulates.
TEST_F(TemporalMotion, AccumulatedIndirectRestartsWithTheShadowHistory) {
    rt::Settings s = settings(true);
    ASSERT_TRUE(s.set("temporal.indirect", "on").ok());
    Sequence seq(ctx(), 48, 48, s);
    const ecs::Entity block = named(seq.scene(), "tall-block");
    std::vector<std::string> exports = k_motion_exports;
    exports.insert(exports.end(), {"indirect.denoised", "temporal.indirect"});
    render::FrameOutputs prev = seq.next(exports);
    size_t restarted = 0, accumulated = 0;
    for (int f = 1; f < 6; ++f) {
        seq.scene().registry.patch<ecs::Transform>(block, [](ecs::Transform& t) { t.position.x -= 0.03f; });
        render::FrameOutputs cur = seq.next(exports);
        const rt::Image& state = cur.images.at("temporal.state");
        const rt::Image& denoised = cur.images.at("indirect.denoised");
        const rt::Image& acc = cur.images.at("temporal.indirect");
        const rt::Image& ids = cur.images.at("gbuffer.ids");
        size_t mismatched = 0;
        for (size_t p = 0; p < size_t(ids.width) * ids.height; ++p) {
            if (ids.rgba[p * 4] == 0.0f) continue;
            const bool fresh = state.rgba[p * 4 + 1] <= 1.0f;
            bool same = acc.rgba[p * 4 + 3] == 1.0f;
            for (int c = 0; c < 3; ++c) same = same && acc.rgba[p * 4 + c] == denoised.rgba[p * 4 + c];
            if (fresh) {
                ++restarted;
                mismatched += !same;
            } else {
                accumulated += !same;
            }
        }
        EXPECT_EQ(mismatched, 0u) << "frame " << f;
        prev = std::move(cur);
    }
    EXPECT_GT(restarted, 20u) << "the block must uncover pixels for the test to mean anything";
    EXPECT_GT(accumulated, 1000u) << "pixels that keep history must take the accumulated indirect";
}

// The GPU passes against their CPU mirror fed the GPU's inputs of every frame (G-buffer, S and U before the filter,
// the denoised indirect), over a camera pan, temporal.indirect on: S, U and the accumulated indirect agree to float
// rounding, the history lengths exactly.
TEST_F(TemporalMotion, GpuMatchesTheMirror) {
    rt::Settings s = settings(true);
    ASSERT_TRUE(s.set("temporal.indirect", "on").ok());
    Sequence seq(ctx(), 40, 36, s);
    render::cpu::TemporalHistoryCpu history;
    const std::vector<std::string> exports = {
        "gbuffer.ids", "gbuffer.position", "gbuffer.normal", "gbuffer.motion",      "shadow.s",          "shadow.u",
        "temporal.s",  "temporal.u",       "temporal.state", "indirect.unshadowed", "indirect.denoised", "temporal.indirect"};
    for (int f = 0; f < 6; ++f) {
        if (f > 0) turn_camera(seq.scene(), 0.7f);
        const render::FrameOutputs o = seq.next(exports);
        render::cpu::GBufferImages g;
        g.ids = o.images.at("gbuffer.ids");
        g.position = o.images.at("gbuffer.position");
        g.normal = o.images.at("gbuffer.normal");
        g.motion = o.images.at("gbuffer.motion");
        render::cpu::ShadowTrace su{o.images.at("shadow.s"), o.images.at("shadow.u")};
        const render::passes::TemporalOptions to = render::passes::temporal_options(seq.snapshot());
        shared::TemporalParams tp = to.params;
        tp.lights_changed = f == 0 ? 1u : 0u;   // the LGH is built on the first frame only
        render::cpu::TemporalHistoryCpu next = render::cpu::cpu_temporal(
            g, seq.snapshot().camera.view_proj, o.images.at("indirect.unshadowed"), su, history, tp);
        rt::Image indirect = o.images.at("indirect.denoised");
        render::cpu::cpu_temporal_indirect(g, indirect, history, next, tp);
        history = std::move(next);
        const rt::Image& gs = o.images.at("temporal.s");
        const rt::Image& gu = o.images.at("temporal.u");
        const rt::Image& gi = o.images.at("temporal.indirect");
        const rt::Image& gstate = o.images.at("temporal.state");
        size_t length_mismatch = 0, kept = 0, indirect_changed = 0;
        double max_rel = 0;
        for (size_t p = 0; p < size_t(gs.width) * gs.height; ++p) {
            length_mismatch += gstate.rgba[p * 4 + 1] != history.state.rgba[p * 4 + 1];
            kept += history.state.rgba[p * 4 + 1] > 1.0f;
            indirect_changed += gi.rgba[p * 4] != o.images.at("indirect.denoised").rgba[p * 4];
            for (int c = 0; c < 4; ++c)
                for (const auto& [a, b] : {std::pair{&gs, &su.s}, std::pair{&gu, &su.u}, std::pair{&gi, &indirect}}) {
                    const double x = a->rgba[p * 4 + c], y = b->rgba[p * 4 + c];
                    max_rel = std::max(max_rel, std::abs(x - y) / std::max({std::abs(x), std::abs(y), 1e-6}));
                }
        }
        EXPECT_EQ(length_mismatch, 0u) << "frame " << f;
        EXPECT_LT(max_rel, 1e-4) << "frame " << f;
        if (f > 0) {
            EXPECT_GT(kept, size_t(gs.width) * gs.height / 2) << "frame " << f;
        }
        // S and U reach their cap (4) at frame 3: from then on the final indirect accumulates; before, it restarts.
        if (f >= 3) {
            EXPECT_GT(indirect_changed, size_t(gs.width) * gs.height / 2) << "frame " << f << ": the history must act";
        } else {
            EXPECT_EQ(indirect_changed, 0u) << "frame " << f << ": S and U below their cap";
        }
    }
}

// temporal = off: no temporal pass in the plan; auto: none on the first frame, one from the second on; the
// temporal-indirect pass only with temporal.indirect on and the temporal pass running.
TEST_F(TemporalMotion, OffRunsNothing) {
    auto has_pass = [](const render::FrameOutputs& o, const std::string& name) {
        for (const auto& p : o.passes)
            if (p.name == name) return true;
        return false;
    };
    auto has_temporal = [&](const render::FrameOutputs& o) { return has_pass(o, "temporal"); };
    Sequence off(ctx(), 16, 16, settings(false));
    EXPECT_FALSE(has_temporal(off.next()));
    EXPECT_FALSE(has_temporal(off.next()));
    rt::Settings s = settings(false);
    ASSERT_TRUE(s.set("temporal", "auto").ok());
    Sequence aut(ctx(), 16, 16, s);
    EXPECT_FALSE(has_temporal(aut.next()));
    const render::FrameOutputs second = aut.next();
    EXPECT_TRUE(has_temporal(second));
    EXPECT_FALSE(has_pass(second, "temporal-indirect")) << "temporal.indirect is off by default";
    rt::Settings with_indirect = s;
    ASSERT_TRUE(with_indirect.set("temporal.indirect", "on").ok());
    Sequence ind(ctx(), 16, 16, with_indirect);
    EXPECT_FALSE(has_pass(ind.next(), "temporal-indirect")) << "no temporal pass on the first frame: nothing to add to";
    EXPECT_TRUE(has_pass(ind.next(), "temporal-indirect"));
    ASSERT_TRUE(s.set("lgh.shadows", "off").ok());
    Sequence unshadowed(ctx(), 16, 16, s);
    unshadowed.next();
    EXPECT_FALSE(has_temporal(unshadowed.next())) << "nothing to filter without shadow samples";
}

}  // namespace
