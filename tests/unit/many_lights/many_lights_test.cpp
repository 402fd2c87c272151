// Many direct lights through the LGH (issue 18), what needs no GPU: the isotropic profile against the direct
// pass's point-light formula, membership (direct.many_lights, the threshold, key lights), the arena with N
// lights and a VPL-emitting sun, and the CPU mirror's many-light term (energy of its hierarchy, unshadowed sum
// against the direct lights' sum).
#include <gtest/gtest.h>

#include <cmath>

#include "ecs/components/directional_light.h"
#include "ecs/components/point_light.h"
#include "ecs/components/vpl_emitter.h"
#include "render/cpu/cpu_many_lights.h"
#include "render/cpu/ray_scene.h"
#include "render/lgh/many_lights.h"
#include "render/scene_geometry.h"
#include "runtime/scene/builtin_arena.h"
#include "runtime/scene/builtin_scenes.h"
#include "shared/lgh_splat.h"
#include "shared/lights.h"
#include "shared/vpl.h"
#include "tests/support/render_test.h"

namespace {

shared::GpuLight point(glm::vec3 p, glm::vec3 intensity, float range = 0.0f) {
    shared::GpuLight l{};
    l.kind = shared::k_light_point;
    l.position = p;
    l.color = intensity;
    l.range = range;
    return l;
}

// With ε = 0 the isotropic profile of flux 4πI is the direct pass's unshadowed point light, at every receiver.
TEST(ManyLightsMath, IsotropicProfileIsThePointLightOfTheDirectPass) {
    const glm::vec3 albedo(0.7f, 0.5f, 0.3f);
    for (int i = 0; i < 200; ++i) {
        const float u = float(i) / 200.0f;
        const glm::vec3 x(3.0f * std::sin(7.0f * u), 0.2f * u, 2.0f * std::cos(5.0f * u));
        const glm::vec3 n = glm::normalize(glm::vec3(std::sin(11.0f * u), 1.0f, 0.3f * std::cos(3.0f * u)));
        const shared::GpuLight l = point(glm::vec3(0.5f, 1.5f + u, -0.2f), glm::vec3(2.0f, 1.0f, 0.5f) * (1.0f + u));
        const shared::LightSample s = shared::sample_light(l, x, n, albedo, glm::vec2(0.5f), 1.0f);
        shared::SplatParams p{};
        p.profile = shared::k_lgh_profile_isotropic;
        const glm::vec3 c = shared::lgh_light_radiance(p.profile, l.position, glm::vec3(0.0f), glm::vec3(0.0f),
                                                       shared::isotropic_flux(l.color), x, n, albedo, 0.0f);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], s.contribution[k], 1e-5f * s.contribution[k] + 1e-12f);
    }
    // The ε-bound's bias: the factor d² / (d² + ε²).
    const glm::vec3 x(0.0f), n(0.0f, 1.0f, 0.0f), y(0.0f, 0.5f, 0.0f), phi(4.0f);
    const float eps = 0.5f;
    const glm::vec3 a = shared::isotropic_radiance(y, phi, x, n, glm::vec3(1.0f), eps * eps);
    const glm::vec3 b = shared::isotropic_radiance(y, phi, x, n, glm::vec3(1.0f), 0.0f);
    EXPECT_NEAR(a.x / b.x, 0.25f / (0.25f + 0.25f), 1e-6f);
}

render::FrameSnapshot snapshot_with(std::vector<shared::GpuLight> lights, const std::vector<std::pair<const char*, const char*>>& set) {
    render::FrameSnapshot s;
    s.lights = std::move(lights);
    for (const auto& [k, v] : set) EXPECT_TRUE(s.settings.set(k, v).ok()) << k;
    return s;
}

TEST(ManyLightsMembership, SettingThresholdAndKeyLights) {
    std::vector<shared::GpuLight> lights;
    shared::GpuLight sun{};
    sun.kind = shared::k_light_directional;
    lights.push_back(sun);
    shared::GpuLight spot = point(glm::vec3(0.0f), glm::vec3(1.0f));
    spot.kind = shared::k_light_spot;
    lights.push_back(spot);
    lights.push_back(point(glm::vec3(1.0f), glm::vec3(1.0f), 3.0f));   // range-limited: a key light
    for (int i = 0; i < 70; ++i) lights.push_back(point(glm::vec3(float(i), 1.0f, 0.0f), glm::vec3(0.1f)));

    // auto: 70 eligible lights > 64
    render::lgh::ManyLights m = render::lgh::many_light_members(snapshot_with(lights, {}));
    ASSERT_EQ(m.members.size(), 70u);
    EXPECT_FALSE(m.is_member(0));
    EXPECT_FALSE(m.is_member(1));
    EXPECT_FALSE(m.is_member(2));
    EXPECT_TRUE(m.is_member(3));
    EXPECT_TRUE(m.is_member(72));
    EXPECT_EQ(m.members.front(), 3u);
    // auto at or below the threshold: none
    EXPECT_TRUE(render::lgh::many_light_members(snapshot_with(lights, {{"direct.many_lights.threshold", "70"}})).empty());
    // off: none; on: every eligible one even under the threshold
    EXPECT_TRUE(render::lgh::many_light_members(snapshot_with(lights, {{"direct.many_lights", "off"}})).empty());
    const auto few = snapshot_with({sun, point(glm::vec3(0.0f), glm::vec3(1.0f))}, {{"direct.many_lights", "on"}});
    EXPECT_EQ(render::lgh::many_light_members(few).members.size(), 1u);

    // The members' level-0 lights: flux 4πI, at the light, normal 0.
    const render::FrameSnapshot s = snapshot_with(lights, {});
    const std::vector<shared::Vpl> v = render::lgh::many_light_vpls(s, m);
    ASSERT_EQ(v.size(), 70u);
    EXPECT_EQ(v[5].position, lights[8].position);
    EXPECT_NEAR(v[5].flux.x, 4.0f * 3.14159265f * 0.1f, 1e-6f);
    EXPECT_EQ(v[5].normal, glm::vec3(0.0f));
}

size_t point_lights(rt::Scene& s) { return s.registry.storage<ecs::PointLight>().size(); }

TEST(ManyLightsArena, BuildsWithNLightsAndASunEmittingVpls) {
    for (uint32_t n : {100u, 1000u, 100000u}) {
        rt::ArenaOptions o;
        o.point_lights = n;
        o.light_range = 0.0f;
        o.sun_vpl_paths = 2048;
        rt::Scene s = rt::make_arena(o);
        EXPECT_EQ(point_lights(s), n);
        // Total power stays that of the 300-light arena.
        glm::dvec3 power(0.0);
        for (auto [e, l] : s.registry.view<ecs::PointLight>().each()) {
            (void)e;
            power += glm::dvec3(l.intensity);
            EXPECT_EQ(l.range, 0.0f);
        }
        rt::Scene ref = rt::make_arena(rt::ArenaOptions{});
        glm::dvec3 ref_power(0.0);
        for (auto [e, l] : ref.registry.view<ecs::PointLight>().each()) {
            (void)e;
            ref_power += glm::dvec3(l.intensity);
        }
        EXPECT_NEAR(power.x / ref_power.x, 1.0, 0.1) << n;
        size_t emitters = 0;
        for (auto [e, em] : s.registry.view<ecs::VplEmitter>().each()) {
            EXPECT_TRUE(s.registry.all_of<ecs::DirectionalLight>(e));
            EXPECT_EQ(em.path_budget, 2048u);
            ++emitters;
        }
        EXPECT_EQ(emitters, 1u);
    }
    // The default arena is as before: 300 lights of range 3, no emitter.
    rt::Scene d = rt::make_arena(rt::ArenaOptions{});
    EXPECT_EQ(point_lights(d), 300u);
    EXPECT_EQ(d.registry.storage<ecs::VplEmitter>().size(), 0u);

    // Through the settings.
    rt::Settings set;
    ASSERT_TRUE(set.set("arena.lights", "1000").ok());
    ASSERT_TRUE(set.set("arena.light_range", "0").ok());
    auto s = rt::make_builtin_scene("arena", set);
    ASSERT_TRUE(s.ok()) << s.error().message;
    EXPECT_EQ(point_lights(*s), 1000u);
    EXPECT_EQ(s->settings.integer("arena.lights"), 1000);
    EXPECT_FALSE(set.set("arena.lights", "100001").ok());
}

// The CPU mirror's many-light term on the arena: its hierarchy conserves the members' flux at every level, and
// unshadowed with ε = 0 and level 0 drawn it approaches the direct sum of the same lights (direct.many_lights = off)
// as alpha grows.
TEST(ManyLightsCpu, HierarchyConservesFluxAndTheUnshadowedSumConverges) {
    rt::ArenaOptions o;
    o.point_lights = 400;
    o.light_range = 0.0f;
    rt::Scene scene = rt::make_arena(o);
    // Without the sun: the direct pass's sum is then the point lights' alone.
    std::vector<ecs::Entity> suns;
    for (auto [e, l] : scene.registry.view<ecs::DirectionalLight>().each()) {
        (void)l;
        suns.push_back(e);
    }
    for (ecs::Entity e : suns) scene.registry.replace<ecs::DirectionalLight>(e, ecs::DirectionalLight{glm::vec3(0.0f), 0.0f});
    test::RenderSetup setup;
    setup.width = setup.height = 40;
    ASSERT_TRUE(setup.settings.set("gi", "direct").ok());
    ASSERT_TRUE(setup.settings.set("direct.shadows", "off").ok());
    ASSERT_TRUE(setup.settings.set("lgh.epsilon", "0").ok());
    ASSERT_TRUE(setup.settings.set("direct.many_lights", "off").ok());
    auto ref_snap = test::snapshot_of(scene, setup);
    ASSERT_TRUE(ref_snap.ok());
    render::cpu::CpuRenderer cpu;
    render::FrameRequest req;
    req.exports = {"direct", "gbuffer.position"};
    auto ref = cpu.render(*ref_snap, req);
    ASSERT_TRUE(ref.ok()) << ref.error().message;
    const rt::Image& sum = ref->images.at("direct");
    std::vector<uint8_t> mask(size_t(sum.width) * sum.height, 1);

    ASSERT_TRUE(setup.settings.set("direct.many_lights", "on").ok());
    // Level 0 (the lights themselves) drawn near each receiver, out to r_0 = alpha h_1 / 2: the sum becomes exact
    // as alpha grows. (With lgh.min_level = 1 it converges to the level-1 grid lights' approximation instead.)
    ASSERT_TRUE(setup.settings.set("lgh.min_level", "0").ok());
    double previous = 1e30;
    for (const char* alpha : {"1", "2", "4", "8", "16"}) {
        ASSERT_TRUE(setup.settings.set("lgh.alpha", alpha).ok());
        auto snap = test::snapshot_of(scene, setup);
        ASSERT_TRUE(snap.ok());
        req.exports = {"many.direct", "direct"};
        auto out = cpu.render(*snap, req);
        ASSERT_TRUE(out.ok()) << out.error().message;
        EXPECT_EQ(out->counters.at("many.members"), 400.0);
        // The direct pass lit none of the members (and the sun is off): zero.
        double direct = 0;
        for (float v : out->images.at("direct").rgba) direct += std::abs(v);
        EXPECT_EQ(direct, double(setup.width * setup.height));   // only the alpha channel (1 per pixel)
        const double e = test::masked_relmse(out->images.at("many.direct"), sum, mask);
        std::printf("CPU mirror, unshadowed many-light LGH vs direct sum, alpha %s: relmse %.3g\n", alpha, e);
        EXPECT_LT(e, previous);
        previous = e;
    }
    EXPECT_LT(previous, 1e-3);

    // Energy: each level of the hierarchy carries the members' whole flux.
    render::SceneGeometry geometry;
    ASSERT_TRUE(geometry.update(*ref_snap).ok());
    auto rays = render::cpu::RayScene::create(geometry.scene());
    ASSERT_TRUE(rays.ok());
    auto snap = test::snapshot_of(scene, setup);
    ASSERT_TRUE(snap.ok());
    const render::cpu::GBufferImages gb = render::cpu::cpu_gbuffer(*snap, **rays);
    auto ml = render::cpu::cpu_many_lights(*snap, gb, **rays);
    ASSERT_TRUE(ml.ok()) << ml.error().message;
    double flux = 0;
    for (const shared::GpuLight& l : snap->lights)
        if (l.kind == shared::k_light_point) flux += double(shared::isotropic_flux(l.color).y);
    ASSERT_GE(ml->header.levels, 2u);
    for (uint32_t level = 1; level <= ml->header.levels; ++level) {
        double f = 0;
        for (const shared::GridLight& g : ml->lights)
            if (g.level == level) f += g.intensity.y;
        EXPECT_NEAR(f / flux, 1.0, 1e-4) << "level " << level;
    }
}

}  // namespace
