// The Embree references (render/cpu/heightfield_reference.h) on analytic cases, and the method against them:
// horizon and visibility-SH error as the azimuth count and the samples per level grow, and the image error of
// terrain.gi against the path-traced reference.
#include <gtest/gtest.h>

#include <cstdio>

#include "render/cpu/heightfield_cpu.h"
#include "render/cpu/heightfield_reference.h"
#include "render/scene_geometry.h"
#include "shared/heightfield_march.h"
#include "tests/support/render_test.h"
#include "tests/unit/heightfield/quadrature.h"
#include "tests/unit/heightfield/terrain_scenes.h"

namespace {

using hftest::k_pi;

struct World {
    render::FrameSnapshot snap;
    render::SceneGeometry geometry;
    std::unique_ptr<render::cpu::RayScene> rays;
};

std::unique_ptr<World> world_of(const rt::Scene& scene, int size) {
    auto w = std::make_unique<World>();
    test::RenderSetup setup;
    setup.width = setup.height = size;
    auto snap = test::snapshot_of(scene, setup);
    EXPECT_TRUE(snap.ok()) << snap.error().message;
    w->snap = std::move(*snap);
    EXPECT_TRUE(w->geometry.update(w->snap).ok());
    auto rays = render::cpu::RayScene::create(w->geometry.scene());
    EXPECT_TRUE(rays.ok());
    w->rays = std::move(*rays);
    return w;
}

TEST(HeightfieldReference, RayCastHorizonOfARidgeIsAnalytic) {
    const float x0 = 160.0f, half_width = 12.0f, peak = 16.0f;
    auto w = world_of(hftest::terrain_test_scene(rt::ridge_height_field(193, 33, x0, half_width, peak)), 8);
    for (float x : {16.0f, 80.0f, 136.0f}) {
        const float s = render::cpu::reference_horizon_sin(*w->rays, w->snap.terrains[0], glm::vec2(x, 16.0f), 0.0f, 30);
        EXPECT_NEAR(std::asin(s) * 180.0 / k_pi, std::atan(peak / (x0 - x)) * 180.0 / k_pi, 0.05) << x;
    }
}

TEST(HeightfieldReference, FlatTerrainVisibilityAndPathTracedSkyAreExact) {
    hftest::TestSceneOptions o;
    o.sky = o.ground = glm::vec3(1.0f);
    auto w = world_of(hftest::terrain_test_scene(rt::flat_height_field(33, 33), o), 24);
    const shared::HfSh v = render::cpu::reference_visibility_sh(*w->rays, w->snap.terrains[0], glm::vec2(16.0f), 256);
    // Upper hemisphere: y_0 = 2π·Y00, y_2 = π·0.4886, y_12 = -π/2·0.3732, the rest 0.
    EXPECT_NEAR(v.c[12], -0.5 * k_pi * 0.373176333, 1e-3);
    EXPECT_NEAR(v.c[0], 2.0 * k_pi * 0.282094792, 1e-3);
    EXPECT_NEAR(v.c[2], k_pi * 0.488602512, 1e-3);
    for (int i : {1, 3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 14, 15}) EXPECT_NEAR(v.c[i], 0.0, 1e-3) << i;
    const render::cpu::GBufferImages g = render::cpu::cpu_gbuffer(w->snap, *w->rays);
    render::cpu::TerrainReferenceOptions ro;
    ro.spp = 16;
    const render::cpu::TerrainReference ref = render::cpu::reference_terrain_gi(w->snap, g, *w->rays, ro);
    for (int y = 0; y < 24; ++y)
        for (int x = 0; x < 24; ++x) {
            if (g.ids.pixel(x, y)[0] != 1.0f) continue;
            EXPECT_NEAR(ref.sky.pixel(x, y)[0], 0.6f, 1e-5f);      // every upward path escapes
            EXPECT_EQ(ref.indirect.pixel(x, y)[0], 0.0f);           // nothing to bounce from
        }
}

// Mean absolute horizon error (degrees) of the pyramid march against ray casting on a noise terrain, at a
// grid of receivers and azimuths, for several samples per level; it must shrink as s grows.
TEST(HeightfieldReference, HorizonErrorShrinksWithSamplesPerLevel) {
    rt::TerrainNoise n;
    n.seed = 3;
    n.ridge = 0.7f;
    hftest::TestSceneOptions o;
    o.height_scale = 16.0f;
    auto w = world_of(hftest::terrain_test_scene(rt::generate_height_field(97, 97, n), o), 8);
    std::vector<double> err;
    for (uint32_t s : {1u, 2u, 4u}) {
        render::TerrainSnapshot t = w->snap.terrains[0];
        t.gi.samples_per_level = s;
        const render::cpu::HeightfieldTerrainCpu tc = render::cpu::cpu_heightfield_terrain(w->snap, t);
        shared::HfData data;
        data.params = &tc.params;
        data.heights = tc.heights.data();
        double sum = 0.0;
        int count = 0;
        for (int j = 8; j < 97; j += 16)
            for (int i = 8; i < 97; i += 16)
                for (int a = 0; a < 16; ++a) {
                    const float phi = float(2.0 * k_pi * a / 16);
                    const glm::vec2 p{float(i), float(j)};
                    const float h0 = shared::hf_height_sample(uint32_t(i), uint32_t(j), data);
                    const float got = shared::hf_horizon_sin(p, h0, glm::vec2(std::cos(phi), std::sin(phi)), data);
                    const float ref = render::cpu::reference_horizon_sin(*w->rays, t, p, phi, 24);
                    sum += std::abs(std::asin(double(got)) - std::asin(double(ref))) * 180.0 / k_pi;
                    ++count;
                }
        err.push_back(sum / count);
        std::printf("samples per level %u: mean horizon error %.2f deg\n", s, err.back());
    }
    EXPECT_LT(err[2], err[0]);
    EXPECT_LT(err[2], 3.0);
}

// terrain.gi against the path-traced reference (same environment function, albedo, one bounce, sun), as the
// azimuth count grows.
TEST(HeightfieldReference, ImageErrorAgainstPathTracedReference) {
    rt::TerrainNoise n;
    n.seed = 11;
    n.ridge = 0.7f;
    hftest::TestSceneOptions o;
    o.height_scale = 14.0f;
    o.env = ecs::Environment::Kind::overcast;
    o.sun = true;
    o.camera_height = 60.0f;
    auto w = world_of(hftest::terrain_test_scene(rt::generate_height_field(65, 65, n), o), 40);
    const render::cpu::GBufferImages g = render::cpu::cpu_gbuffer(w->snap, *w->rays);
    render::cpu::TerrainReferenceOptions ro;
    ro.spp = 256;
    const render::cpu::TerrainReference ref = render::cpu::reference_terrain_gi(w->snap, g, *w->rays, ro);
    std::vector<uint8_t> mask(size_t(40) * 40);
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 40; ++x) mask[size_t(y) * 40 + x] = g.ids.pixel(x, y)[0] == 1.0f;
    std::vector<double> err_gi, err_ind, ratio;
    for (uint32_t m : {4u, 32u}) {
        render::FrameSnapshot snap = w->snap;
        snap.terrains[0].gi.azimuths = m;
        const render::cpu::HeightfieldCpu hf = render::cpu::cpu_heightfield(snap, g);
        err_gi.push_back(test::masked_relmse(hf.gi, ref.gi, mask));
        err_ind.push_back(test::masked_relmse(hf.indirect, ref.indirect, mask));
        double a = 0.0, b = 0.0;
        for (size_t i = 0; i < mask.size(); ++i)
            if (mask[i]) {
                a += hf.indirect.rgba[i * 4];
                b += ref.indirect.rgba[i * 4];
            }
        ratio.push_back(a / b);

        std::printf("m = %2u: relmse terrain.gi %.5f, sky %.5f, indirect %.3f; mean indirect / reference %.3f\n", m,
                    err_gi.back(), test::masked_relmse(hf.sky, ref.sky, mask), err_ind.back(), ratio.back());
    }
    EXPECT_LT(err_gi[1], 2e-3);
    EXPECT_LT(err_ind[1], err_ind[0]);
    EXPECT_NEAR(ratio[1], 1.0, 0.1);
}

}  // namespace
