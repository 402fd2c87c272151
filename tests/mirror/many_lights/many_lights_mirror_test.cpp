// Many direct lights through the LGH (issue 18) on the GPU: every stage of the many-light path against the CPU
// mirror fed the GPU's input of that stage (hierarchy, splat, shadow selection and rays, denoise) and end to end;
// the unshadowed many-light light converging to the direct pass's sum of the same lights; the frame graph leaving
// the many-light passes out when the frame has no members.
#include <gtest/gtest.h>

#include <cstring>

#include "ecs/components/directional_light.h"
#include "render/cpu/cpu_lgh_shadow.h"
#include "render/cpu/cpu_lgh_splat.h"
#include "render/cpu/cpu_many_lights.h"
#include "render/cpu/ray_scene.h"
#include "render/lgh/many_lights.h"
#include "render/passes/many_lights.h"
#include "render/scene_geometry.h"
#include "runtime/scene/builtin_arena.h"
#include "tests/support/gpu_test.h"
#include "tests/support/render_test.h"

namespace {

using test::buffer_of;
using test::GpuTest;

using Frame = test::GpuFrame;

Frame render_gpu(render::vk::Context& ctx, const rt::Scene& scene, int size, const rt::Settings& settings,
                 std::vector<std::string> exports = {}) {
    return test::render_gpu_frame(ctx, scene, size, size, settings, std::move(exports));
}

rt::Scene arena(uint32_t lights, float range = 0.0f, bool sun = true) {
    rt::ArenaOptions o;
    o.point_lights = lights;
    o.light_range = range;
    rt::Scene s = rt::make_arena(o);
    if (!sun) {
        std::vector<ecs::Entity> suns;
        for (auto [e, l] : s.registry.view<ecs::DirectionalLight>().each()) {
            (void)l;
            suns.push_back(e);
        }
        for (ecs::Entity e : suns) s.registry.replace<ecs::DirectionalLight>(e, ecs::DirectionalLight{glm::vec3(0.0f), 0.0f});
    }
    return s;
}

rt::Settings many_settings(bool shadows) {
    rt::Settings s;
    EXPECT_TRUE(s.set("gi", "direct").ok());
    EXPECT_TRUE(s.set("direct.many_lights", "on").ok());
    EXPECT_TRUE(s.set("direct.shadows", shadows ? "on" : "off").ok());
    EXPECT_TRUE(s.set("lgh.alpha", "2").ok());
    EXPECT_TRUE(s.set("shadow.samples", "4").ok());
    return s;
}

using test::gbuffer_of;

// Every stage of the many-light path against the mirror fed the GPU's previous stage, then end to end.
TEST_F(GpuTest, ManyLightStagesMatchTheMirror) {
    const rt::Scene scene = arena(500);
    Frame f = render_gpu(ctx(), scene, 48, many_settings(true),
                         {"many.lgh", "gbuffer.ids", "gbuffer.position", "gbuffer.normal", "gbuffer.albedo",
                          "gbuffer.motion", "many.unshadowed", "many.shadow.s", "many.shadow.u", "many.direct",
                          "direct", "final"});
    const render::FrameOutputs& o = f.out;
    EXPECT_EQ(o.counters.at("many.members"), 500.0);
    const auto header = buffer_of<shared::LghHeader>(o, "many.lgh.header").at(0);
    const auto lights = buffer_of<shared::GridLight>(o, "many.lgh.lights");
    EXPECT_EQ(header.valid_vpls, 500u);
    EXPECT_EQ(header.levels, shared::lgh_level_count(500));

    // The hierarchy: the mirror's own build from the snapshot has the same grid lights and flux per level.
    render::SceneGeometry geometry;
    ASSERT_TRUE(geometry.update(f.snap).ok());
    auto rays = render::cpu::RayScene::create(geometry.scene());
    ASSERT_TRUE(rays.ok());
    const render::cpu::GBufferImages gb = gbuffer_of(o);
    auto own = render::cpu::cpu_many_lights(f.snap, gb, **rays);
    ASSERT_TRUE(own.ok()) << own.error().message;
    EXPECT_EQ(own->lights.size(), lights.size());
    for (uint32_t level = 1; level <= header.levels; ++level) {
        double a = 0, b = 0;
        for (const auto& g : lights) a += g.level == level ? g.intensity.y : 0.0f;
        for (const auto& g : own->lights) b += g.level == level ? g.intensity.y : 0.0f;
        EXPECT_NEAR(a, b, 1e-4 * b) << "level " << level;
    }

    // Splat, selection, rays and denoise: the mirror fed the GPU's hierarchy and G-buffer.
    auto fed = render::cpu::cpu_many_lights(f.snap, gb, **rays, &header, &lights);
    ASSERT_TRUE(fed.ok()) << fed.error().message;
    const auto& ids = o.images.at("gbuffer.ids");
    const auto mask = test::interior_mask(ids, ids);
    const double e_splat = test::masked_relmse(o.images.at("many.unshadowed"), fed->unshadowed, mask);
    const double e_u = test::masked_relmse(o.images.at("many.shadow.u"), fed->u, mask);
    const double e_s = test::masked_relmse(o.images.at("many.shadow.s"), fed->s, mask);
    const double e_direct = test::masked_relmse(o.images.at("many.direct"), fed->direct, mask);
    std::printf("GPU vs CPU mirror (fed the GPU's hierarchy), 48x48, 500 lights: splat %.3g, U %.3g, S %.3g, "
                "many.direct %.3g\n", e_splat, e_u, e_s, e_direct);
    EXPECT_LE(e_splat, 1e-8);
    EXPECT_LE(e_u, 1e-4);
    EXPECT_LE(e_s, 1e-3);
    EXPECT_LE(e_direct, 1e-3);
    // Shadows do something in the arena (pillars, crates, walls): S < U somewhere, never above it.
    double s_sum = 0, u_sum = 0;
    for (size_t i = 0; i < fed->s.rgba.size(); i += 4) {
        s_sum += o.images.at("many.shadow.s").rgba[i + 1];
        u_sum += o.images.at("many.shadow.u").rgba[i + 1];
    }
    EXPECT_LT(s_sum, 0.98 * u_sum);
    EXPECT_GT(s_sum, 0.2 * u_sum);

    // End to end: the CPU renderer from the snapshot alone.
    render::cpu::CpuRenderer cpu;
    render::FrameRequest req;
    req.exports = {"many.direct", "direct"};
    auto c = cpu.render(f.snap, req);
    ASSERT_TRUE(c.ok()) << c.error().message;
    const double e_end = test::masked_relmse(o.images.at("many.direct"), c->images.at("many.direct"), mask);
    const double e_key = test::masked_relmse(o.images.at("direct"), c->images.at("direct"), mask);
    std::printf("end to end: many.direct %.3g, direct (key lights only) %.3g\n", e_end, e_key);
    EXPECT_LE(e_end, 1e-3);
    EXPECT_LE(e_key, 1e-3);
}

// Unshadowed, with ε = 0: the many-light term approaches the direct pass's sum of the same lights as alpha grows,
// and with level 0 drawn (lgh.min_level = 0) it is closer still.
TEST_F(GpuTest, UnshadowedManyLightsConvergeToTheDirectSum) {
    const rt::Scene scene = arena(400, 0.0f, false);
    rt::Settings s = many_settings(false);
    ASSERT_TRUE(s.set("lgh.epsilon", "0").ok());
    ASSERT_TRUE(s.set("direct.many_lights", "off").ok());
    Frame ref = render_gpu(ctx(), scene, 48, s, {"direct", "gbuffer.ids"});
    EXPECT_EQ(ref.out.plan.find("many-"), std::string::npos);
    const rt::Image& sum = ref.out.images.at("direct");
    const auto& ids = ref.out.images.at("gbuffer.ids");
    std::vector<uint8_t> all(size_t(ids.width) * ids.height, 1);
    ASSERT_TRUE(s.set("direct.many_lights", "on").ok());
    // lgh.min_level = 1: the level-1 grid lights' approximation (reported; alpha alone does not make it exact).
    for (const char* alpha : {"1", "2", "4"}) {
        ASSERT_TRUE(s.set("lgh.alpha", alpha).ok());
        Frame f = render_gpu(ctx(), scene, 48, s, {"many.direct"});
        const double e = test::masked_relmse(f.out.images.at("many.direct"), sum, all);
        std::printf("unshadowed many-light LGH vs direct sum (48x48, 400 lights, eps 0), min_level 1, alpha %s: "
                    "relmse %.3g\n", alpha, e);
        EXPECT_LT(e, 0.3);
    }
    // lgh.min_level = 0: the lights themselves out to r_0 = alpha h_1 / 2, exact in the limit.
    ASSERT_TRUE(s.set("lgh.min_level", "0").ok());
    double previous = 1e30;
    for (const char* alpha : {"1", "2", "4", "8", "16"}) {
        ASSERT_TRUE(s.set("lgh.alpha", alpha).ok());
        Frame f = render_gpu(ctx(), scene, 48, s, {"many.direct"});
        const double e = test::masked_relmse(f.out.images.at("many.direct"), sum, all);
        std::printf("  min_level 0, alpha %s: relmse %.3g\n", alpha, e);
        EXPECT_LT(e, previous);
        previous = e;
    }
    EXPECT_LT(previous, 1e-3);
}

// --stats counts the many-light splat's fragments as it draws them (far culling on): blended <= rasterised at every
// pixel, and counting changes nothing in the image.
TEST_F(GpuTest, ManyLightSplatFragmentsAreCountedWithoutChangingTheImage) {
    const rt::Scene scene = arena(500);
    test::RenderSetup setup;
    setup.width = setup.height = 48;
    setup.settings = many_settings(true);
    auto snap = test::snapshot_of(scene, setup);
    ASSERT_TRUE(snap.ok()) << snap.error().message;
    auto gpu = render::GpuRenderer::create(ctx());
    ASSERT_TRUE(gpu.ok()) << gpu.error().message;
    render::FrameRequest plain;
    plain.exports = {"many.direct"};
    render::FrameRequest counted = plain;
    counted.stats = true;
    counted.exports.push_back("many.lgh.overdraw");
    auto a = (*gpu)->render(*snap, plain);
    ASSERT_TRUE(a.ok()) << a.error().message;
    auto b = (*gpu)->render(*snap, counted);
    ASSERT_TRUE(b.ok()) << b.error().message;
    EXPECT_EQ(a->counters.count("many.lgh.overdraw.mean"), 0u);
    const rt::Image& od = b->images.at("many.lgh.overdraw");
    size_t blended = 0;
    for (size_t i = 0; i < od.rgba.size(); i += 4) {
        EXPECT_LE(od.rgba[i], od.rgba[i + 1]);
        blended += od.rgba[i] > 0.0f;
    }
    EXPECT_GT(blended, od.rgba.size() / 8);
    EXPECT_GT(b->counters.at("many.lgh.overdraw.mean"), 1.0);
    EXPECT_GE(b->counters.at("many.lgh.rasterised.mean"), b->counters.at("many.lgh.overdraw.mean"));
    EXPECT_GE(b->counters.at("many.lgh.overdraw.max"), b->counters.at("many.lgh.overdraw.p95"));
    const rt::Image& x = a->images.at("many.direct");
    const rt::Image& y = b->images.at("many.direct");
    ASSERT_EQ(x.rgba.size(), y.rgba.size());
    EXPECT_EQ(std::memcmp(x.rgba.data(), y.rgba.data(), x.rgba.size() * sizeof(float)), 0);
}

bool has_many_passes(const std::string& plan) { return plan.find("many-lgh-splat") != std::string::npos; }

// The frame graph leaves the many-light passes out when the frame has no members.
TEST_F(GpuTest, PlanHasManyLightPassesOnlyWithMembers) {
    auto plan_of = [&](const rt::Scene& scene, const rt::Settings& settings) {
        test::RenderSetup setup;
        setup.width = setup.height = 32;
        setup.settings = settings;
        auto snap = test::snapshot_of(scene, setup);
        EXPECT_TRUE(snap.ok());
        auto gpu = render::GpuRenderer::create(ctx());
        auto p = (*gpu)->plan(*snap);
        EXPECT_TRUE(p.ok()) << p.error().message;
        return *p;
    };
    rt::Settings s;
    ASSERT_TRUE(s.set("gi", "direct").ok());
    // The default arena: 300 lights of range 3, key lights all.
    EXPECT_FALSE(has_many_passes(plan_of(rt::make_arena(rt::ArenaOptions{}), s)));
    // 300 unbounded lights: auto turns on (> 64) ...
    const std::string on = plan_of(arena(300), s);
    EXPECT_TRUE(has_many_passes(on));
    for (const char* p : {"many-lgh-bounds", "many-lgh-compact", "many-shadow-trace", "many-shadow-denoise"})
        EXPECT_NE(on.find(p), std::string::npos) << p;
    // ... but not at or below the threshold, nor when off.
    ASSERT_TRUE(s.set("direct.many_lights.threshold", "300").ok());
    EXPECT_FALSE(has_many_passes(plan_of(arena(300), s)));
    ASSERT_TRUE(s.set("direct.many_lights", "off").ok());
    EXPECT_FALSE(has_many_passes(plan_of(arena(300), s)));
    // Shadows off: the splat without the shadow passes.
    ASSERT_TRUE(s.set("direct.many_lights", "on").ok());
    ASSERT_TRUE(s.set("direct.shadows", "off").ok());
    const std::string unshadowed = plan_of(arena(300), s);
    EXPECT_TRUE(has_many_passes(unshadowed));
    EXPECT_EQ(unshadowed.find("many-shadow-trace"), std::string::npos);
}

}  // namespace
