// Shadowed LGH light (issue L4): the GPU's sample selection, shadow rays and denoiser against the CPU mirror fed
// each GPU stage's input; order independence of the race; the ratio in an open and in a fully shadowed scene;
// the error against brute-force VPLs with visibility.
#include <gtest/gtest.h>

#include <cstring>

#include "ecs/components/spot_light.h"
#include "ecs/components/transform.h"
#include "ecs/components/vpl_emitter.h"
#include "render/cpu/cpu_lgh_shadow.h"
#include "render/cpu/cpu_lgh_splat.h"
#include "render/cpu/ray_scene.h"
#include "render/passes/lgh_shadow.h"
#include "render/scene_geometry.h"
#include "runtime/scene/builtin_scenes.h"
#include "runtime/scene/loader_transform.h"
#include "runtime/scene/scene_build.h"
#include "tests/support/gpu_test.h"
#include "tests/support/render_test.h"

namespace {

using test::GpuTest;

using test::buffer_of;

rt::Settings shadow_settings(const std::string& vpls, const std::string& samples) {
    rt::Settings s;
    EXPECT_TRUE(s.set("gi", "lgh").ok());
    EXPECT_TRUE(s.set("vpl.count", vpls).ok());
    EXPECT_TRUE(s.set("lgh.alpha", "2").ok());
    EXPECT_TRUE(s.set("shadow.samples", samples).ok());
    return s;
}

using Frame = test::GpuFrame;

Frame render_gpu(render::vk::Context& ctx, const rt::Scene& scene, int size, const rt::Settings& settings,
                 std::vector<std::string> exports = {}) {
    return test::render_gpu_frame(ctx, scene, size, size, settings, std::move(exports));
}

rt::Scene builtin(const char* name) {
    auto scene = rt::make_builtin_scene(name);
    EXPECT_TRUE(scene.ok());
    return std::move(*scene);
}

using test::gbuffer_of;

const std::vector<std::string> k_stage_exports = {
    "lgh", "gbuffer.ids", "gbuffer.position", "gbuffer.normal", "gbuffer.albedo", "gbuffer.motion",
    "shadow.slots", "shadow.sums.0", "shadow.s", "shadow.u", "indirect", "indirect.unshadowed"};

// Every stage of the GPU against the mirror fed the GPU's input of that stage.
TEST_F(GpuTest, ShadowStagesMatchTheMirrorStageByStage) {
    Frame f = render_gpu(ctx(), builtin("cornell"), 40, shadow_settings("16130", "4"), k_stage_exports);
    const render::FrameOutputs& o = f.out;
    const auto header = buffer_of<shared::LghHeader>(o, "lgh.header").at(0);
    const auto lights = buffer_of<shared::GridLight>(o, "lgh.lights");
    const render::cpu::GBufferImages gb = gbuffer_of(o);
    const render::passes::SplatOptions so = render::passes::splat_options(f.snap);
    const shared::SplatParams sp = render::cpu::splat_params(header, so.alpha, so.min_level, so.eps);
    const shared::ShadowParams shp = render::passes::shadow_params(so);
    ASSERT_EQ(shp.samples, 4u);

    // Selection: the same winner (key and light) per sub-sample; Σf to float rounding.
    const render::cpu::ShadowSelection sel = render::cpu::cpu_shadow_select(gb, lights, sp, shp);
    const auto gpu_slots = buffer_of<uint64_t>(o, "shadow.slots");
    ASSERT_EQ(gpu_slots.size(), sel.slots.size());
    // The winner is the light id (the low word); the key bits may differ in the last place (the GPU's sqrt and
    // division round differently from the CPU's).
    size_t same = 0, same_key = 0, with_winner = 0, lost = 0;
    for (size_t i = 0; i < gpu_slots.size(); ++i) {
        same += (gpu_slots[i] & 0xffffffffu) == (sel.slots[i] & 0xffffffffu);
        same_key += gpu_slots[i] == sel.slots[i];
        with_winner += sel.slots[i] != ~uint64_t(0);
        lost += sel.slots[i] != ~uint64_t(0) && gpu_slots[i] == ~uint64_t(0);
    }
    std::printf("winners: %zu of %zu sub-samples identical, %zu with identical keys (%zu with a candidate, %zu lost "
                "on the GPU)\n", same, gpu_slots.size(), same_key, with_winner, lost);
    EXPECT_GT(with_winner, gpu_slots.size() / 2);
    EXPECT_EQ(lost, 0u) << "no sub-sample may lose its candidates (full-screen proxies cover whole tiles)";
    EXPECT_GE(double(same), 0.9999 * double(gpu_slots.size()));
    const rt::Image& sums0 = o.images.at("shadow.sums.0");
    double sum_err = 0, sum_ref = 0;
    for (size_t p = 0; p < sel.sums.size() / 4; ++p)
        for (size_t m = 0; m < 4; ++m) {
            sum_err += std::abs(double(sums0.rgba[p * 4 + m]) - sel.sums[p * 4 + m]);
            sum_ref += sel.sums[p * 4 + m];
        }
    EXPECT_LE(sum_err, 1e-5 * sum_ref);

    // Shadow rays: the mirror fed the GPU's winners and sums.
    render::cpu::ShadowSelection gsel;
    gsel.samples = 4;
    gsel.slots = gpu_slots;
    for (size_t p = 0; p < gpu_slots.size() / 4; ++p)
        for (size_t m = 0; m < 4; ++m) gsel.sums.push_back(sums0.rgba[p * 4 + m]);
    render::SceneGeometry geometry;
    ASSERT_TRUE(geometry.update(f.snap).ok());
    auto rays = render::cpu::RayScene::create(geometry.scene());
    ASSERT_TRUE(rays.ok());
    const render::cpu::ShadowTrace tr =
        render::cpu::cpu_shadow_trace(gb, lights, gsel, sp, shp, **rays, f.snap.ray_epsilon);
    const auto& ids = o.images.at("gbuffer.ids");
    const auto mask = test::interior_mask(ids, ids);
    size_t agree = 0, pixels = 0;
    for (size_t p = 0; p < mask.size(); ++p) {
        if (!mask[p]) continue;
        ++pixels;
        const float a = o.images.at("shadow.s").rgba[p * 4 + 1], b = tr.s.rgba[p * 4 + 1];
        agree += std::abs(a - b) <= 1e-4f * std::max(std::abs(b), 1e-6f);
    }
    std::printf("shadowed estimate S: %zu of %zu interior pixels agree\n", agree, pixels);
    EXPECT_GE(double(agree), 0.999 * double(pixels));
    EXPECT_LE(test::masked_relmse(o.images.at("shadow.u"), tr.u, mask), 1e-8);

    // Denoise: the mirror fed the GPU's S, U and splat.
    render::cpu::ShadowTrace gsu{o.images.at("shadow.s"), o.images.at("shadow.u")};
    const rt::Image ind = render::cpu::cpu_shadow_denoise(gb, o.images.at("indirect.unshadowed"), gsu,
                                                          render::passes::k_shadow_denoise_steps);
    const double e = test::masked_relmse(o.images.at("indirect"), ind, mask);
    std::printf("denoised indirect GPU vs CPU relmse %.3g\n", e);
    EXPECT_LE(e, 1e-4);
}

// The race keeps the same winners whatever order the lights are drawn in.
TEST_F(GpuTest, WinnersDoNotDependOnTheDrawOrder) {
    rt::Settings s = shadow_settings("16130", "4");
    Frame a = render_gpu(ctx(), builtin("cornell"), 32, s, {"shadow.slots"});
    ASSERT_TRUE(s.set("debug.reverse_splat", "on").ok());
    Frame b = render_gpu(ctx(), builtin("cornell"), 32, s, {"shadow.slots"});
    const auto sa = buffer_of<uint64_t>(a.out, "shadow.slots"), sb = buffer_of<uint64_t>(b.out, "shadow.slots");
    ASSERT_EQ(sa.size(), sb.size());
    size_t differ = 0, winners = 0;
    for (size_t i = 0; i < sa.size(); ++i) {
        differ += sa[i] != sb[i];
        winners += sa[i] != ~uint64_t(0);
    }
    EXPECT_GT(winners, sa.size() / 2);
    EXPECT_EQ(differ, 0u);
}

// A small lit patch over a floor: with nothing between them every shadow ray is unoccluded (R = 1, the shadowed
// light equals the unshadowed); a plate between them shadows every ray (R = 0 under it).
rt::Scene patch_scene(bool plate) {
    rt::Scene s;
    s.name = plate ? "patch-plate-floor" : "patch-floor";
    rt::add_mesh_entity(s, std::move(rt::MeshBuilder("floor").grid(40.0f, 8, 0.0f)).build(), glm::vec3(0.8f));
    rt::add_mesh_entity(s, std::move(rt::MeshBuilder("patch").quad({-0.5f, 2, -0.5f}, {-0.5f, 2, 0.5f},
                                                                     {0.5f, 2, 0.5f}, {0.5f, 2, -0.5f})).build(),
                        glm::vec3(0.9f));
    if (plate) rt::add_mesh_entity(s, std::move(rt::MeshBuilder("plate").grid(60.0f, 4, 1.0f)).build(), glm::vec3(0.5f));
    ecs::Entity spot = s.registry.create();
    ecs::Transform t;
    t.position = glm::vec3(0.0f, 1.5f, 0.0f);
    t.rotation = rt::loader::look_rotation(glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1));
    s.registry.emplace<ecs::Transform>(spot, t);
    ecs::SpotLight sl;
    sl.intensity = glm::vec3(50.0f);
    sl.inner_cone = 0.6f;
    sl.outer_cone = 0.7f;
    s.registry.emplace<ecs::SpotLight>(spot, sl);
    ecs::VplEmitter em;
    em.path_budget = 4000;
    em.max_bounces = 1;
    s.registry.emplace<ecs::VplEmitter>(spot, em);
    // Under the plate (y = 0.6) when there is one, else above.
    if (plate)
        rt::add_camera(s, glm::vec3(0.0f, 0.6f, 4.0f), glm::vec3(0.0f, 0.0f, 0.0f), 1.2f, 0.05f, 100.0f);
    else
        rt::add_camera(s, glm::vec3(0.0f, 1.0f, 5.0f), glm::vec3(0.0f, 0.0f, 0.0f), 1.2f, 0.05f, 100.0f);
    return s;
}

TEST_F(GpuTest, RatioIsOneInTheOpenAndZeroBehindAClosedPlate) {
    for (bool plate : {false, true}) {
        Frame f = render_gpu(ctx(), patch_scene(plate), 40, shadow_settings("4000", "4"),
                             {"indirect", "indirect.unshadowed", "gbuffer.position"});
        const rt::Image& shadowed = f.out.images.at("indirect");
        const rt::Image& open = f.out.images.at("indirect.unshadowed");
        const rt::Image& pos = f.out.images.at("gbuffer.position");
        size_t floor = 0;
        for (size_t i = 0; i < pos.rgba.size(); i += 4) {
            if (!(pos.rgba[i + 3] > 0.0f) || std::abs(pos.rgba[i + 1]) > 1e-3f) continue;   // floor pixels
            if (!(open.rgba[i + 1] > 0.0f)) continue;
            ++floor;
            if (plate)
                EXPECT_EQ(shadowed.rgba[i + 1], 0.0f) << "pixel " << i / 4;
            else
                EXPECT_NEAR(shadowed.rgba[i + 1], open.rgba[i + 1], 1e-6f * open.rgba[i + 1]) << "pixel " << i / 4;
        }
        std::printf("%s: %zu lit floor pixels\n", plate ? "plate" : "open", floor);
        EXPECT_GT(floor, 400u);
    }
}

// Against the brute-force VPL sum with visibility on the same VPLs (the CPU mirror): the error for k = 1 and 4
// (reported; bounded loosely, the acceptance figure is measured by `gridlight bench shadows`).
TEST_F(GpuTest, ErrorAgainstBruteForceVplsWithVisibility) {
    const rt::Scene scene = builtin("cornell");
    Frame ref_frame = render_gpu(ctx(), scene, 48, [] {
        rt::Settings s = shadow_settings("16130", "4");
        (void)s.set("gi", "ir");
        return s;
    }(), {"indirect", "gbuffer.ids"});
    const auto& ids = ref_frame.out.images.at("gbuffer.ids");
    const auto mask = test::interior_mask(ids, ids);
    double e1 = 0, e4 = 0;
    for (const char* k : {"1", "4"}) {
        Frame f = render_gpu(ctx(), scene, 48, shadow_settings("16130", k), {"indirect"});
        const double e = test::masked_relmse(f.out.images.at("indirect"), ref_frame.out.images.at("indirect"), mask);
        (std::string(k) == "1" ? e1 : e4) = e;
    }
    std::printf("relmse against brute-force VPLs with visibility, 48x48: k = 1 %.4f, k = 4 %.4f\n", e1, e4);
    EXPECT_LT(e4, e1 * 1.05);
    EXPECT_LE(e4, 0.1);
}

}  // namespace
