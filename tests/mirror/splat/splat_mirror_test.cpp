// The LGH splat (issue L3): the GPU's light volumes against the CPU mirror summing the same grid lights, against
// the unshadowed brute-force VPL sum, far receivers, the eye inside light volumes, the far plane, the overdraw
// counter and the LGH kept across frames.
#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <numeric>

#include "ecs/components/camera.h"
#include "ecs/components/spot_light.h"
#include "ecs/components/transform.h"
#include "ecs/components/vpl_emitter.h"
#include "render/cpu/cpu_lgh_splat.h"
#include "runtime/scene/builtin_scenes.h"
#include "runtime/scene/loader_transform.h"
#include "runtime/scene/scene_build.h"
#include "tests/support/gpu_test.h"
#include "tests/support/render_test.h"

namespace {

using test::GpuTest;

using test::buffer_of;

rt::Settings lgh_settings(const std::string& vpls, const std::string& alpha, const std::string& min_level) {
    rt::Settings s;
    EXPECT_TRUE(s.set("gi", "lgh").ok());
    EXPECT_TRUE(s.set("lgh.shadows", "off").ok());
    EXPECT_TRUE(s.set("vpl.count", vpls).ok());
    EXPECT_TRUE(s.set("lgh.alpha", alpha).ok());
    EXPECT_TRUE(s.set("lgh.min_level", min_level).ok());
    return s;
}

struct Splat {
    render::FrameSnapshot snap;
    render::FrameOutputs gpu;
    rt::Image cpu, cpu_blended;
};

// The GPU frame, and the CPU mirror's splat of the GPU's own G-buffer, VPLs and grid lights.
Splat render_splat(render::vk::Context& ctx, const rt::Scene& scene, int size, const rt::Settings& settings,
                   bool count = false) {
    test::RenderSetup setup;
    setup.width = setup.height = size;
    setup.settings = settings;
    auto snap = test::snapshot_of(scene, setup);
    EXPECT_TRUE(snap.ok()) << snap.error().message;
    render::FrameRequest req;
    req.exports = {"vpls", "lgh", "indirect.unshadowed", "gbuffer.ids", "gbuffer.position", "gbuffer.normal",
                   "gbuffer.albedo"};
    if (count) req.exports.push_back("lgh.overdraw");
    req.stats = count;
    auto gpu = render::GpuRenderer::create(ctx);
    auto g = (*gpu)->render(*snap, req);
    EXPECT_TRUE(g.ok()) << g.error().message;
    Splat s{std::move(*snap), std::move(*g), {}, {}};
    render::cpu::GBufferImages gb;
    gb.position = s.gpu.images.at("gbuffer.position");
    gb.normal = s.gpu.images.at("gbuffer.normal");
    gb.albedo = s.gpu.images.at("gbuffer.albedo");
    const auto header = buffer_of<shared::LghHeader>(s.gpu, "lgh.header");
    const auto lights = buffer_of<shared::GridLight>(s.gpu, "lgh.lights");
    const auto vpls = buffer_of<shared::Vpl>(s.gpu, "vpls");
    const float eps = float(s.snap.settings.real("lgh.epsilon")) * s.snap.scene_radius;
    const shared::SplatParams p =
        render::cpu::splat_params(header.at(0), float(s.snap.settings.real("lgh.alpha")),
                                  uint32_t(s.snap.settings.integer("lgh.min_level")), eps);
    s.cpu = render::cpu::cpu_lgh_splat(gb, lights, vpls, p, &s.cpu_blended);
    return s;
}

rt::Scene builtin(const char* name) {
    auto scene = rt::make_builtin_scene(name);
    EXPECT_TRUE(scene.ok());
    return std::move(*scene);
}

double relmse_interior(const Splat& s, const rt::Image& a, const rt::Image& b) {
    const auto& ids = s.gpu.images.at("gbuffer.ids");
    return test::masked_relmse(a, b, test::interior_mask(ids, ids));
}

double sum_of(const rt::Image& im) {
    double t = 0;
    for (size_t i = 0; i < im.rgba.size(); i += 4) t += im.rgba[i] + im.rgba[i + 1] + im.rgba[i + 2];
    return t;
}

class SplatModes : public GpuTest, public ::testing::WithParamInterface<std::pair<const char*, const char*>> {};

// The same grid lights summed by the rasteriser and by the CPU's range queries: the same image up to the order of
// the float additions.
TEST_P(SplatModes, GpuSplatEqualsTheMirrorOnTheGpusLights) {
    const auto [alpha, min_level] = GetParam();
    Splat s = render_splat(ctx(), builtin("cornell"), 48, lgh_settings("10000", alpha, min_level));
    EXPECT_GT(s.gpu.counters.at("lgh.lights"), 1000.0);
    EXPECT_GT(sum_of(s.cpu), 0.0);
    const double e = relmse_interior(s, s.gpu.images.at("indirect.unshadowed"), s.cpu);
    std::printf("alpha %s, min level %s: GPU vs CPU splat relmse %.3g\n", alpha, min_level, e);
    EXPECT_LE(e, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(AlphaAndMinLevel, SplatModes,
                         ::testing::Values(std::pair{"1", "1"}, std::pair{"2", "1"}, std::pair{"1", "0"},
                                           std::pair{"4", "0"}));

// Larger alpha blends over more lights: the LGH approaches the brute-force sum over the VPLs; with level 0
// (the raw VPLs near the receiver) and the largest alpha it is within 1e-3 (measured 1.3e-4 at 128²).
TEST_F(GpuTest, SplatApproachesTheUnshadowedVplSumAsAlphaGrows) {
    const rt::Scene scene = builtin("cornell");
    rt::Settings ir = lgh_settings("10000", "1", "1");
    ASSERT_TRUE(ir.set("gi", "ir").ok());
    test::RenderSetup setup;
    setup.width = setup.height = 48;
    setup.settings = ir;
    auto snap = test::snapshot_of(scene, setup);
    ASSERT_TRUE(snap.ok());
    render::FrameRequest req;
    req.exports = {"indirect", "gbuffer.ids"};
    auto gpu = render::GpuRenderer::create(ctx());
    auto ref = (*gpu)->render(*snap, req);
    ASSERT_TRUE(ref.ok()) << ref.error().message;
    auto error = [&](const char* alpha, const char* min_level) {
        Splat s = render_splat(ctx(), scene, 48, lgh_settings("10000", alpha, min_level));
        return relmse_interior(s, s.gpu.images.at("indirect.unshadowed"), ref->images.at("indirect"));
    };
    const double e1 = error("1", "1"), e2 = error("2", "1"), e16 = error("16", "0");
    std::printf("relmse against the unshadowed VPL sum: alpha 1 %.4f, alpha 2 %.4f, alpha 16 + level 0 %.2g\n", e1,
                e2, e16);
    EXPECT_LT(e2, e1);
    EXPECT_LE(e2, 0.1);
    EXPECT_LE(e16, 1e-3);
}

// A small lit patch above a large floor: every floor point is more than 3 r_L from the VPLs, where only the top
// level (drawn full screen) reaches; it gives the far field of the patch's VPLs (within 5 %: the top level's few
// lights at their luminance-weighted centres).
TEST_F(GpuTest, ReceiversFarOutsideTheVplsGetTheTopLevelsLight) {
    rt::Scene s;
    s.name = "patch-over-floor";
    rt::add_mesh_entity(s, std::move(rt::MeshBuilder("floor").grid(40.0f, 8, 0.0f)).build(), glm::vec3(0.8f));
    // The patch at y = 2 faces down; a spot light under it points up at it, so only the patch is lit directly.
    rt::add_mesh_entity(s, std::move(rt::MeshBuilder("patch").quad({-0.1f, 2, -0.1f}, {-0.1f, 2, 0.1f},
                                                                     {0.1f, 2, 0.1f}, {0.1f, 2, -0.1f})).build(),
                        glm::vec3(0.9f));
    ecs::Entity spot = s.registry.create();
    ecs::Transform t;
    t.position = glm::vec3(0.0f, 1.5f, 0.0f);
    t.rotation = rt::loader::look_rotation(glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1));
    s.registry.emplace<ecs::Transform>(spot, t);
    ecs::SpotLight sl;
    sl.intensity = glm::vec3(50.0f);
    sl.inner_cone = 0.15f;
    sl.outer_cone = 0.18f;
    s.registry.emplace<ecs::SpotLight>(spot, sl);
    ecs::VplEmitter em;
    em.path_budget = 4000;
    em.max_bounces = 1;
    s.registry.emplace<ecs::VplEmitter>(spot, em);
    rt::add_camera(s, glm::vec3(0.0f, 6.0f, 9.0f), glm::vec3(0.0f, 0.0f, 0.0f), 1.2f, 0.05f, 100.0f);

    Splat sp = render_splat(ctx(), s, 48, lgh_settings("4000", "1", "1"));
    const auto header = buffer_of<shared::LghHeader>(sp.gpu, "lgh.header").at(0);
    const float r_top = 1.0f * header.level[header.levels - 1].spacing;
    const auto vpls = buffer_of<shared::Vpl>(sp.gpu, "vpls");
    ASSERT_GT(vpls.size(), 1000u);
    for (const shared::Vpl& v : vpls) ASSERT_NEAR(v.position.y, 2.0f, 1e-3f) << "only the patch holds VPLs";
    ASSERT_LT(3.0f * r_top, 1.5f) << "the floor lies beyond 3 r_L of every VPL";
    // Brute force over the same VPLs at the same floor points.
    const rt::Image& pos = sp.gpu.images.at("gbuffer.position");
    const rt::Image& nrm = sp.gpu.images.at("gbuffer.normal");
    const rt::Image& alb = sp.gpu.images.at("gbuffer.albedo");
    const rt::Image& got = sp.gpu.images.at("indirect.unshadowed");
    const float eps = float(sp.snap.settings.real("lgh.epsilon")) * sp.snap.scene_radius;
    double num = 0, den = 0;
    size_t floor_pixels = 0;
    for (size_t i = 0; i < pos.rgba.size(); i += 4) {
        if (!(pos.rgba[i + 3] > 0.0f) || std::abs(pos.rgba[i + 1]) > 1e-3f) continue;
        const glm::vec3 x(pos.rgba[i], pos.rgba[i + 1], pos.rgba[i + 2]);
        const glm::vec3 n(nrm.rgba[i], nrm.rgba[i + 1], nrm.rgba[i + 2]);
        const glm::vec3 a(alb.rgba[i], alb.rgba[i + 1], alb.rgba[i + 2]);
        glm::vec3 ref(0.0f);
        for (const shared::Vpl& v : vpls) ref += shared::vpl_contribution(v, x, n, a, eps * eps);
        ASSERT_GT(got.rgba[i + 1], 0.0f) << "floor pixel " << i / 4 << " gets no light";
        num += std::abs(double(got.rgba[i + 1]) - ref.y);
        den += ref.y;
        ++floor_pixels;
    }
    ASSERT_GT(floor_pixels, 500u);
    std::printf("far floor: %zu pixels, relative L1 error against the VPL sum %.4f\n", floor_pixels, num / den);
    EXPECT_LE(num / den, 0.05);
}

// The eye inside many light volumes (inside the box, near the floor) and a far plane that cuts the volumes behind
// the back wall: no light goes missing (the GPU still equals the mirror, which knows no camera).
TEST_F(GpuTest, EyeInsideLightVolumesAndVolumesCrossingTheFarPlane) {
    rt::Scene scene = builtin("cornell");
    ecs::Camera cam = scene.registry.get<ecs::Camera>(scene.camera);
    ecs::Transform tr = scene.registry.get<ecs::Transform>(scene.camera);
    tr.position = glm::vec3(0.278f, 0.03f, 0.05f);   // metres: inside the box, 3 cm over the floor
    cam.z_far = 0.56f;                               // just beyond the back wall (z = 0.559 m)
    scene.registry.replace<ecs::Camera>(scene.camera, cam);
    scene.registry.replace<ecs::Transform>(scene.camera, tr);
    Splat s = render_splat(ctx(), scene, 40, lgh_settings("10000", "1", "1"));
    const double e = relmse_interior(s, s.gpu.images.at("indirect.unshadowed"), s.cpu);
    std::printf("eye inside the box, far plane at the back wall: GPU vs CPU relmse %.3g\n", e);
    EXPECT_GT(sum_of(s.cpu), 0.0);
    EXPECT_LE(e, 1e-6);
}

// The overdraw counter counts exactly the lights that add light at each pixel (what the mirror counts), and the
// rasterised fragments bound it.
TEST_F(GpuTest, OverdrawCounterCountsTheBlendedLightsExactly) {
    Splat s = render_splat(ctx(), builtin("cornell"), 40, lgh_settings("10000", "1", "1"), true);
    const rt::Image& od = s.gpu.images.at("lgh.overdraw");
    const rt::Image& pos = s.gpu.images.at("gbuffer.position");
    size_t pixels = 0, equal = 0;
    for (size_t i = 0; i < od.rgba.size(); i += 4) {
        if (!(pos.rgba[i + 3] > 0.0f)) continue;
        ++pixels;
        EXPECT_LE(od.rgba[i], od.rgba[i + 1]);
        equal += od.rgba[i] == s.cpu_blended.rgba[i];
    }
    ASSERT_GT(pixels, 1000u);
    // A light whose contribution rounds to zero on one side only can differ: allow one pixel in a thousand.
    EXPECT_GE(double(equal), 0.999 * double(pixels));
    EXPECT_GT(s.gpu.counters.at("lgh.overdraw.mean"), 5.0);
    EXPECT_GE(s.gpu.counters.at("lgh.rasterised.mean"), s.gpu.counters.at("lgh.overdraw.mean"));
    EXPECT_GE(s.gpu.counters.at("lgh.overdraw.max"), s.gpu.counters.at("lgh.overdraw.p95"));
}

// A second frame with the same VPLs imports the LGH: no build passes, the same splat.
TEST_F(GpuTest, UnchangedVplsKeepTheLghAcrossFrames) {
    const rt::Scene scene = builtin("cornell");
    render::Extractor ex;
    render::ExtractRequest req;
    req.width = req.height = 16;
    req.overrides = lgh_settings("3000", "1", "1");
    auto gpu = render::GpuRenderer::create(ctx());
    render::FrameRequest fr;
    fr.exports = {"indirect.unshadowed"};
    auto s0 = ex.extract(scene, req);
    ASSERT_TRUE(s0.ok());
    auto f0 = (*gpu)->render(*s0, fr);
    ASSERT_TRUE(f0.ok()) << f0.error().message;
    EXPECT_NE(f0->plan.find("'lgh-sort'"), std::string::npos);
    req.frame = 1;
    auto s1 = ex.extract(scene, req);
    ASSERT_TRUE(s1.ok());
    auto f1 = (*gpu)->render(*s1, fr);
    ASSERT_TRUE(f1.ok()) << f1.error().message;
    EXPECT_EQ(f1->plan.find("'lgh-sort'"), std::string::npos) << f1->plan;
    EXPECT_NE(std::find(f1->imported.begin(), f1->imported.end(), "lgh"), f1->imported.end());
    EXPECT_EQ(f0->images.at("indirect.unshadowed").rgba, f1->images.at("indirect.unshadowed").rgba);
}

// Tile culling (lgh.tile_cull, shared/lgh_splat.h) only takes away fragments outside every light's support: the
// images are bit-identical with it off — unshadowed, with shadow-sample selection, interleaved, with raw VPLs at
// level 0, and with the eye inside light volumes — and fewer fragments are rasterised.
struct CullCase {
    const char* name;
    std::vector<std::pair<const char*, const char*>> set;
    bool eye_inside = false;
};

class TileCull : public GpuTest, public ::testing::WithParamInterface<CullCase> {};

TEST_P(TileCull, SameImageFewerFragments) {
    rt::Scene scene = builtin("cornell");
    if (GetParam().eye_inside) {
        ecs::Transform tr = scene.registry.get<ecs::Transform>(scene.camera);
        tr.position = glm::vec3(0.278f, 0.03f, 0.05f);   // inside the box, 3 cm over the floor
        scene.registry.replace<ecs::Transform>(scene.camera, tr);
    }
    std::map<std::string, render::FrameOutputs> out;
    for (const char* cull : {"on", "off"}) {
        test::RenderSetup setup;
        setup.width = 96;
        setup.height = 64;
        setup.settings = lgh_settings("30000", "1", "1");
        for (const auto& [k, v] : GetParam().set) ASSERT_TRUE(setup.settings.set(k, v).ok()) << k;
        ASSERT_TRUE(setup.settings.set("lgh.tile_cull", cull).ok());
        auto snap = test::snapshot_of(scene, setup);
        ASSERT_TRUE(snap.ok()) << snap.error().message;
        render::FrameRequest req;
        req.exports = {"indirect", "indirect.unshadowed"};
        req.stats = true;
        auto gpu = render::GpuRenderer::create(ctx());
        ASSERT_TRUE(gpu.ok());
        auto f = (*gpu)->render(*snap, req);
        ASSERT_TRUE(f.ok()) << f.error().message;
        EXPECT_EQ(f->plan.find("'lgh-splat-tiles'") != std::string::npos, std::string(cull) == "on");
        out[cull] = std::move(*f);
    }
    const render::FrameOutputs &on = out.at("on"), &off = out.at("off");
    for (const char* image : {"indirect", "indirect.unshadowed"}) {
        if (!off.images.count(image)) continue;
        EXPECT_EQ(on.images.at(image).rgba, off.images.at(image).rgba) << image;
    }
    EXPECT_GT(std::accumulate(on.images.at("indirect").rgba.begin(), on.images.at("indirect").rgba.end(), 0.0), 0.0);
    EXPECT_EQ(on.counters.at("lgh.overdraw.mean"), off.counters.at("lgh.overdraw.mean"));
    const double r_on = on.counters.at("lgh.rasterised.mean"), r_off = off.counters.at("lgh.rasterised.mean");
    std::printf("%s: rasterised fragments per pixel %.1f with tile culling, %.1f without (blended %.1f)\n",
                GetParam().name, r_on, r_off, on.counters.at("lgh.overdraw.mean"));
    EXPECT_LE(r_on, r_off);
    if (!GetParam().eye_inside) {
        EXPECT_LT(r_on, 0.97 * r_off);
    }
}

INSTANTIATE_TEST_SUITE_P(
    Modes, TileCull,
    ::testing::Values(CullCase{"unshadowed", {}}, CullCase{"shadowed", {{"lgh.shadows", "on"}, {"shadow.samples", "4"}}},
                      CullCase{"interleaved", {{"interleave", "2"}}}, CullCase{"raw_vpls", {{"lgh.min_level", "0"}}},
                      CullCase{"alpha2", {{"lgh.alpha", "2"}}}, CullCase{"eye_inside", {}, true}),
    [](const ::testing::TestParamInfo<CullCase>& i) { return std::string(i.param.name); });

}  // namespace
