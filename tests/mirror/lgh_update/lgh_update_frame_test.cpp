// The dynamic LGH update in the renderer (issue D1, setting lgh.update): when one emitter of several changes,
// the frame traces only its light paths again and updates the hierarchy in place. The VPLs are byte for byte
// those of a renderer that traced every path from scratch, the updated hierarchy's grid lights are bit-identical
// to the CPU mirror's build of those VPLs on the same grid, a frame with nothing changed runs no LGH or VPL work,
// and an update the grid cannot take (an emitter brightened beyond the fixed-point headroom) renders the frame
// again with a rebuild.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>

#include "ecs/components/point_light.h"
#include "ecs/components/transform.h"
#include "ecs/components/vpl_emitter.h"
#include "render/cpu/lgh_build.h"
#include "render/snapshot/extract.h"
#include "runtime/scene/builtin_scenes.h"
#include "tests/support/gpu_test.h"
#include "tests/support/render_test.h"

namespace {

using test::buffer_of;
using test::GpuTest;

// Cornell with four more emitters: point lights inside the box, each emitting its own VPLs.
rt::Scene scene_with_emitters(std::vector<ecs::Entity>& lights) {
    auto made = rt::make_builtin_scene("cornell");
    EXPECT_TRUE(made.ok());
    rt::Scene scene = std::move(*made);
    for (uint32_t i = 0; i < 4; ++i) {
        const ecs::Entity e = scene.registry.create();
        ecs::Transform tr;
        tr.position = glm::vec3(0.12f + 0.1f * float(i), 0.35f + 0.03f * float(i), 0.2f + 0.05f * float(i));
        scene.registry.emplace<ecs::Transform>(e, tr);
        scene.registry.emplace<ecs::PointLight>(e, ecs::PointLight{glm::vec3(0.05f + 0.02f * float(i)), 0.0f, 0.0f});
        scene.registry.emplace<ecs::VplEmitter>(e, ecs::VplEmitter{.light = ecs::null, .path_budget = 1200,
                                                                  .max_bounces = 3, .seed = 10 + i});
        lights.push_back(e);
    }
    return scene;
}

rt::Settings update_settings(bool update) {
    rt::Settings s;
    EXPECT_TRUE(s.set("gi", "lgh").ok());
    EXPECT_TRUE(s.set("lgh.shadows", "off").ok());
    EXPECT_TRUE(s.set("lgh.update", update ? "on" : "off").ok());
    EXPECT_TRUE(s.set("lgh.deterministic", "on").ok());
    return s;
}

render::FrameRequest request() {
    render::FrameRequest fr;
    fr.exports = {"vpls", "lgh", "indirect.unshadowed", "gbuffer.position", "gbuffer.normal", "gbuffer.albedo",
                  "gbuffer.motion", "gbuffer.ids", "gbuffer.emission"};
    return fr;
}

void move_light(rt::Scene& scene, ecs::Entity light, glm::vec3 by) {
    ecs::Transform tr = scene.registry.get<ecs::Transform>(light);
    tr.position += by;
    scene.registry.replace<ecs::Transform>(light, tr);
}

// Frames of one renderer over a changing scene: each next() extracts the scene as it is now (frame after frame) and
// renders it.
struct Sequence {
    render::Extractor ex;
    render::ExtractRequest req;
    std::unique_ptr<render::GpuRenderer> gpu;
    render::FrameSnapshot snap;   // the last frame's
    Sequence(render::vk::Context& ctx, int width, int height, const rt::Settings& settings) {
        req.width = width;
        req.height = height;
        req.overrides = settings;
        req.frame = ~0ull;
        auto g = render::GpuRenderer::create(ctx);
        EXPECT_TRUE(g.ok());
        if (g.ok()) gpu = std::move(*g);
    }
    rt::Result<render::FrameOutputs> next(const rt::Scene& scene, const render::FrameRequest& fr = request()) {
        ++req.frame;
        GL_TRY_ASSIGN(snap, ex.extract(scene, req));
        return gpu->render(snap, fr);
    }
};

// The frame's grid lights against the CPU mirror's fixed-point build of the frame's VPLs on the frame's grid.
void expect_mirror(const render::FrameOutputs& f, const std::string& when) {
    SCOPED_TRACE(when);
    const auto vpls = buffer_of<shared::Vpl>(f, "vpls");
    const auto header = buffer_of<shared::LghHeader>(f, "lgh.header").at(0);
    const auto lights = buffer_of<shared::GridLight>(f, "lgh.lights");
    render::cpu::CpuLghOptions o;
    o.accumulation = render::lgh::Accumulation::fixed64;
    auto cpu = render::cpu::build_lgh_cpu(vpls, o, &header);
    ASSERT_TRUE(cpu.ok()) << cpu.error().message;
    EXPECT_EQ(cpu->header.valid_vpls, header.valid_vpls);
    ASSERT_EQ(cpu->lights.size(), lights.size());
    EXPECT_EQ(std::memcmp(cpu->lights.data(), lights.data(), lights.size() * sizeof(shared::GridLight)), 0);
}

// The frame's unshadowed indirect light against the CPU renderer's from the same snapshot, fed the frame's G-buffer,
// VPLs and exported grid lights (a build's layout): after an update the GPU draws the lights by slot, empty slots
// among them, and must add the same light.
void expect_splat_mirror(const render::FrameSnapshot& snap, const render::FrameOutputs& f, const std::string& when) {
    SCOPED_TRACE(when);
    auto c = test::cpu_render_from_gpu(snap, f, {"indirect.unshadowed"});
    ASSERT_TRUE(c.ok()) << c.error().message;
    const rt::Image& gpu = f.images.at("indirect.unshadowed");
    const rt::Image& position = f.images.at("gbuffer.position");
    std::vector<uint8_t> mask(size_t(gpu.width) * gpu.height);
    for (size_t p = 0; p < mask.size(); ++p) mask[p] = position.rgba[p * 4 + 3] > 0.0f;
    EXPECT_LE(test::masked_relmse(gpu, c->images.at("indirect.unshadowed"), mask), 1e-8);
}

TEST_F(GpuTest, OneEmitterChangedUpdatesTheLghInPlace) {
    std::vector<ecs::Entity> lights;
    rt::Scene scene = scene_with_emitters(lights);
    Sequence seq(ctx(), 24, 24, update_settings(true));
    auto f0 = seq.next(scene);
    ASSERT_TRUE(f0.ok()) << f0.error().message;
    EXPECT_NE(f0->plan.find("'lgh-sort'"), std::string::npos);
    EXPECT_EQ(f0->counters.at("vpl.regenerated_emitters"), 5.0);
    expect_mirror(*f0, "first frame");
    expect_splat_mirror(seq.snap, *f0, "first frame");

    // One light moves: only its emitter's paths are traced again, and the hierarchy is updated.
    move_light(scene, lights[2], glm::vec3(0.04f, -0.05f, 0.03f));
    auto f1 = seq.next(scene);
    ASSERT_TRUE(f1.ok()) << f1.error().message;
    EXPECT_EQ(f1->counters.at("vpl.regenerated_emitters"), 1.0);
    EXPECT_EQ(f1->counters.at("lgh.updated"), 1.0);
    EXPECT_EQ(f1->counters.at("lgh.update.voided"), 0.0);
    EXPECT_EQ(f1->plan.find("'lgh-sort'"), std::string::npos) << "no rebuild";
    EXPECT_NE(f1->plan.find("'lgh-update-level1'"), std::string::npos);
    EXPECT_NE(f1->plan.find("'vpl-save'"), std::string::npos);
    expect_mirror(*f1, "after the update");
    expect_splat_mirror(seq.snap, *f1, "after the update");
    // The same VPLs as tracing every emitter again (the slots of the others were kept).
    {
        Sequence fresh(ctx(), 24, 24, update_settings(true));
        auto ff = fresh.next(scene);
        ASSERT_TRUE(ff.ok()) << ff.error().message;
        EXPECT_EQ(ff->counters.at("vpl.regenerated_emitters"), 5.0);
        EXPECT_EQ(ff->buffers.at("vpls").bytes, f1->buffers.at("vpls").bytes);
    }
    EXPECT_NE(f0->images.at("indirect.unshadowed").rgba, f1->images.at("indirect.unshadowed").rgba);

    // Nothing changed: no VPL or LGH work at all.
    auto f2 = seq.next(scene);
    ASSERT_TRUE(f2.ok()) << f2.error().message;
    EXPECT_EQ(f2->counters.at("vpl.regenerated_emitters"), 0.0);
    EXPECT_EQ(f2->counters.at("lgh.updated"), 0.0);
    EXPECT_EQ(f2->plan.find("'lgh-"), f2->plan.find("'lgh-splat")) << "only the splat of the LGH passes";
    EXPECT_EQ(f2->plan.find("'vpl-"), std::string::npos);
    EXPECT_EQ(f1->images.at("indirect.unshadowed").rgba, f2->images.at("indirect.unshadowed").rgba);

    // A light brightened 100x: its VPLs' flux exceeds the grid's fixed-point headroom (2x the largest flux), the
    // update is void and the frame is rendered again with a rebuild on a new grid.
    ecs::PointLight pl = scene.registry.get<ecs::PointLight>(lights[1]);
    pl.intensity *= 100.0f;
    scene.registry.replace<ecs::PointLight>(lights[1], pl);
    auto f3 = seq.next(scene);
    ASSERT_TRUE(f3.ok()) << f3.error().message;
    EXPECT_EQ(f3->counters.at("lgh.update.voided"), 1.0);
    EXPECT_EQ(f3->counters.at("lgh.updated"), 0.0) << "the frame shown is the rebuilt one";
    EXPECT_NE(f3->plan.find("'lgh-sort'"), std::string::npos);
    const auto h1 = buffer_of<shared::LghHeader>(*f1, "lgh.header").at(0);
    const auto h3 = buffer_of<shared::LghHeader>(*f3, "lgh.header").at(0);
    EXPECT_LT(h3.flux_exp, h1.flux_exp) << "the new grid's exponent holds the brighter VPLs";
    expect_mirror(*f3, "after the rebuild");
}

// The update under the full frame: shadow samples, the ratio estimator, interleaving and temporal filtering read
// the updated hierarchy (its sums now in the second buffer) without a validation message, and the frame is finite.
TEST_F(GpuTest, UpdatedLghFeedsShadowsInterleaveAndTemporal) {
    std::vector<ecs::Entity> lights;
    rt::Scene scene = scene_with_emitters(lights);
    rt::Settings settings = update_settings(true);
    ASSERT_TRUE(settings.set("lgh.shadows", "on").ok());
    ASSERT_TRUE(settings.set("interleave", "2").ok());
    Sequence seq(ctx(), 32, 24, settings);
    render::FrameRequest fr;
    fr.exports = {"lgh"};
    for (size_t frame = 0; frame < 3; ++frame) {
        if (frame > 0) move_light(scene, lights[frame], glm::vec3(0.0f, 0.0f, 0.03f));
        auto f = seq.next(scene, fr);
        ASSERT_TRUE(f.ok()) << f.error().message;
        if (frame > 0) {
            EXPECT_EQ(f->counters.at("lgh.updated"), 1.0) << frame;
            EXPECT_NE(f->plan.find("'temporal'"), std::string::npos) << "temporal filtering from the second frame";
        }
        for (float v : f->final.rgba) ASSERT_TRUE(std::isfinite(v));
    }
}

// Switching lgh.update on traces every emitter once into the kept slots (the VPLs themselves did not change), so
// that the next change can be partial.
TEST_F(GpuTest, SwitchingTheUpdateOnTracesEveryEmitterOnce) {
    std::vector<ecs::Entity> lights;
    rt::Scene scene = scene_with_emitters(lights);
    Sequence seq(ctx(), 16, 16, update_settings(false));
    ASSERT_TRUE(seq.next(scene).ok());
    seq.req.overrides = update_settings(true);
    auto f1 = seq.next(scene);
    ASSERT_TRUE(f1.ok()) << f1.error().message;
    EXPECT_EQ(f1->counters.at("vpl.regenerated_emitters"), 5.0);
    move_light(scene, lights[3], glm::vec3(-0.04f, 0.0f, 0.0f));
    auto f2 = seq.next(scene);
    ASSERT_TRUE(f2.ok()) << f2.error().message;
    EXPECT_EQ(f2->counters.at("vpl.regenerated_emitters"), 1.0);
    EXPECT_EQ(f2->counters.at("lgh.updated"), 1.0);
    expect_mirror(*f2, "after switching on and one change");
}

// With lgh.update off nothing changes: every emitter is traced again and the hierarchy rebuilt.
TEST_F(GpuTest, WithoutTheUpdateAChangedEmitterRebuilds) {
    std::vector<ecs::Entity> lights;
    rt::Scene scene = scene_with_emitters(lights);
    Sequence seq(ctx(), 16, 16, update_settings(false));
    ASSERT_TRUE(seq.next(scene).ok());
    move_light(scene, lights[0], glm::vec3(0.0f, 0.05f, 0.0f));
    auto f1 = seq.next(scene);
    ASSERT_TRUE(f1.ok()) << f1.error().message;
    EXPECT_EQ(f1->counters.at("vpl.regenerated_emitters"), 5.0);
    EXPECT_EQ(f1->counters.at("lgh.updated"), 0.0);
    EXPECT_NE(f1->plan.find("'lgh-sort'"), std::string::npos);
    EXPECT_EQ(f1->plan.find("'vpl-save'"), std::string::npos);
}

}  // namespace
