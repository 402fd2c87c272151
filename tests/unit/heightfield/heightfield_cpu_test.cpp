// The height-field GI on the CPU mirror against analytic answers: a flat terrain sees exactly the upper
// hemisphere and gets no indirect light; a single ridge's horizon against its analytic angle; sub-sampling.
#include <gtest/gtest.h>

#include <cstdio>

#include "render/cpu/heightfield_cpu.h"
#include "render/passes/heightfield_params.h"
#include "shared/heightfield_march.h"
#include "tests/support/render_test.h"
#include "tests/unit/heightfield/quadrature.h"
#include "tests/unit/heightfield/terrain_scenes.h"

namespace {

using hftest::k_pi;

shared::HfSh hemisphere_sh() {
    std::vector<double> x, w;
    hftest::gauss_legendre(32, 0.0, 1.0, x, w);
    double acc[16] = {};
    for (size_t i = 0; i < x.size(); ++i)
        for (int k = 0; k < 64; ++k) {
            const double phi = 2.0 * k_pi * (k + 0.5) / 64, c = std::sqrt(1.0 - x[i] * x[i]);
            const shared::HfSh y =
                shared::hf_sh_eval(glm::vec3(float(c * std::cos(phi)), float(c * std::sin(phi)), float(x[i])));
            for (int j = 0; j < 16; ++j) acc[j] += w[i] * (2.0 * k_pi / 64) * y.c[j];
        }
    shared::HfSh h;
    for (int j = 0; j < 16; ++j) h.c[j] = float(acc[j]);
    return h;
}

render::FrameSnapshot snapshot(const rt::Scene& scene, int size, const rt::Settings& settings = {}) {
    test::RenderSetup setup;
    setup.width = setup.height = size;
    setup.settings = settings;
    auto snap = test::snapshot_of(scene, setup);
    EXPECT_TRUE(snap.ok()) << snap.error().message;
    return std::move(*snap);
}

TEST(HeightfieldCpu, FlatTerrainSeesTheUpperHemisphereAndGetsNoIndirectLight) {
    hftest::TestSceneOptions o;
    o.sky = o.ground = glm::vec3(1.0f);  // uniform over the sphere: the SH product with it is exact
    for (uint32_t subsample : {1u, 2u}) {
        const rt::Scene scene = hftest::terrain_test_scene(rt::flat_height_field(33, 33, 0.0f), o);
        render::FrameSnapshot snap = snapshot(scene, 48);
        ASSERT_EQ(snap.terrains.size(), 1u);
        snap.terrains[0].gi.subsample = subsample;
        const render::cpu::HeightfieldTerrainCpu t = render::cpu::cpu_heightfield_terrain(snap, snap.terrains[0]);
        const shared::HfSh hemi = hemisphere_sh();
        // Receivers with a sample in every azimuth (not on the border) see exactly the upper hemisphere.
        for (uint32_t ry = 1; ry + 1 < t.params.rec_d; ++ry)
            for (uint32_t rx = 1; rx + 1 < t.params.rec_w; ++rx)
                for (int c = 0; c < 16; ++c)
                    ASSERT_NEAR(t.vis[(size_t(ry) * t.params.rec_w + rx) * 16 + c], hemi.c[c], 2e-5)
                        << rx << "," << ry << " coefficient " << c;

        render::cpu::CpuRenderer cpu;
        render::FrameRequest req;
        req.exports = {"terrain.sky", "terrain.indirect", "gbuffer.position", "gbuffer.ids"};
        auto out = cpu.render(snap, req);
        ASSERT_TRUE(out.ok()) << out.error().message;
        const rt::Image& sky = out->images.at("terrain.sky");
        const rt::Image& ind = out->images.at("terrain.indirect");
        const rt::Image& pos = out->images.at("gbuffer.position");
        size_t checked = 0;
        for (int y = 0; y < sky.height; ++y)
            for (int x = 0; x < sky.width; ++x) {
                if (out->images.at("gbuffer.ids").pixel(x, y)[0] != 1.0f) continue;
                const float px = pos.pixel(x, y)[0], pz = pos.pixel(x, y)[2];
                for (int k = 0; k < 3; ++k) EXPECT_NEAR(ind.pixel(x, y)[k], 0.0f, 1e-5f);
                if (px < 2.5f || pz < 2.5f || px > 29.5f || pz > 29.5f) continue;  // border receivers see below
                for (int k = 0; k < 3; ++k) EXPECT_NEAR(sky.pixel(x, y)[k], 0.6f, 1e-4f) << x << "," << y;
                ++checked;
            }
        EXPECT_GT(checked, 500u);
    }
}

// A straight ridge along z with a triangular profile (crest height H at column x0, half-width w): from a
// receiver on the flat at column x < x0 - w, the horizon toward +x is atan(H / (x0 - x)) (the crest). The
// pyramid's averaged blockers (box of the level, then bilinear: an effective kernel of ~1.5 level texels) lower a
// crest by about H·F/(4w) for a footprint F, so the ridge is broad next to the sample spacing at the receivers'
// distances (F ≈ 0.19 x distance at s = 4) and the error shrinks with s: measured worst 11.2° (s = 1),
// 4.3° (s = 2), 2.1° (s = 4) at 152 texels from the crest, 0.4° at s = 4 from 72 texels.
TEST(HeightfieldCpu, RidgeHorizonMatchesTheAnalyticAngle) {
    const float x0 = 160.0f, half_width = 64.0f, peak = 40.0f;
    const rt::Scene scene = hftest::terrain_test_scene(rt::ridge_height_field(257, 33, x0, half_width, peak));
    double previous = 1e9;
    for (uint32_t s : {1u, 2u, 4u}) {
        render::FrameSnapshot snap = snapshot(scene, 16);
        snap.terrains[0].gi.samples_per_level = s;
        const render::cpu::HeightfieldTerrainCpu t = render::cpu::cpu_heightfield_terrain(snap, snap.terrains[0]);
        shared::HfData data;
        data.params = &t.params;
        data.heights = t.heights.data();
        double worst = 0.0;
        for (float x : {8.0f, 32.0f, 64.0f, 88.0f}) {
            const float h = shared::hf_horizon_sin(glm::vec2(x, 16.0f), 0.0f, glm::vec2(1.0f, 0.0f), data);
            const double exact = std::atan(double(peak) / (x0 - x)) * 180.0 / k_pi;
            const double got = std::asin(double(h)) * 180.0 / k_pi;
            worst = std::max(worst, std::abs(got - exact));
            std::printf("s=%u receiver x=%5.1f  horizon %6.2f deg, analytic %6.2f deg\n", s, x, got, exact);
            // Prefiltered (averaged) blockers can only lower the crest.
            EXPECT_LE(got, exact + 0.05);
        }
        EXPECT_LT(worst, s == 1 ? 12.5 : (s == 2 ? 5.0 : 2.5)) << "samples per level " << s;
        EXPECT_LT(worst, previous);
        previous = worst;
    }
}

// The key-light option (restricted swath of 3 azimuths π/6 apart around the sun's azimuth, SH visibility ⊗ the
// sun): on a flat terrain it follows the cosine law (within the order-3 lobe's and the truncated product's
// error: measured -7%); behind a ridge that hides the sun it darkens (order-4 SH: a soft shadow, measured 45% of
// the lit value 13° below the horizon, 26% 21° below), in front of it and far enough behind it stays lit.
TEST(HeightfieldCpu, KeySwathFollowsTheCosineLawAndTheRidgeShadow) {
    hftest::TestSceneOptions o;
    o.sun = true;
    o.sun_dir = glm::vec3(-1.0f, -0.45f, 0.0f);  // travels toward -x: the sun is at +x, elevation 24.2°
    o.camera_height = 150.0f;
    const float x0 = 96.0f, half_width = 16.0f, peak = 24.0f;
    for (bool ridge : {false, true}) {
        const rt::Scene scene = hftest::terrain_test_scene(
            ridge ? rt::ridge_height_field(129, 65, x0, half_width, peak) : rt::flat_height_field(129, 65), o);
        render::FrameSnapshot snap = snapshot(scene, 64);
        snap.terrains[0].gi.key_azimuths = 3;
        const render::cpu::HeightfieldTerrainCpu t = render::cpu::cpu_heightfield_terrain(snap, snap.terrains[0]);
        ASSERT_EQ(t.params.key_azimuths, 3u);
        shared::HfData data;
        data.params = &t.params;
        data.key = t.key.data();
        const glm::vec3 to_sun = glm::normalize(-o.sun_dir);
        const float exact = 0.6f / float(k_pi) * 2.0f * to_sun.y;  // albedo/π · E · cos θ on the flat
        for (float x : {16.0f, 64.0f, 72.0f, 120.0f}) {
            const glm::vec3 e = shared::hf_irradiance(shared::hf_key_at(glm::vec2(x, 32.0f), data), glm::vec3(0, 1, 0));
            const float key = 0.6f / float(k_pi) * e.x;
            // Behind the ridge the crest is at atan(24 / (96 - x)): 16.7° (x = 16: lit), 36.9° (64), 45° (72).
            std::printf("%s x=%5.1f key %.4f exact %.4f\n", ridge ? "ridge" : "flat ", x, key, exact);
            if (ridge && x == 64.0f)
                EXPECT_LT(key, 0.6f * exact);
            else if (ridge && x == 72.0f)
                EXPECT_LT(key, 0.35f * exact);
            else
                EXPECT_NEAR(key, exact, 0.12f * exact) << x;
        }
    }
}

TEST(HeightfieldCpu, ParamsBoundEveryLoopBelowTheLavapipeCap) {
    const rt::Scene scene = hftest::terrain_test_scene(rt::flat_height_field(1025, 1025));
    render::FrameSnapshot snap = snapshot(scene, 8);
    snap.terrains[0].gi.azimuths = 64;
    snap.terrains[0].gi.samples_per_level = 4;
    const shared::HfParams p = render::passes::heightfield_params(snap, snap.terrains[0]);
    EXPECT_EQ(p.levels, 12u);  // 1025, 513, ..., 3, 2, 1
    EXPECT_LE(p.azimuths * p.max_samples, shared::k_hf_max_march_steps);
    EXPECT_LE(render::passes::heightfield_lights_per_dispatch(p) * shared::k_hf_area_samples * p.max_samples, 60000u);
    // The march reaches the far corner: τ of the last sample covers the diagonal.
    EXPECT_GE(shared::hf_sample_distance(p.max_samples - 1, p.samples_per_level), 1024.0f * 1.414f);
}

}  // namespace
