// Stiff cases on whole frames (issue Q1): scenes rendered by the GPU renderer with gi=lgh (alpha 1, k = 4,
// shadows on) against brute-force instant radiosity with visibility on the same VPLs (gi=ir), the LGH's
// reference. Each case asserts finite output, energy where it applies, and an error bounded by the error of its
// well-behaved twin (Cornell, or the same scene without the extreme), stated in the test.
#include <gtest/gtest.h>

#include <cmath>

#include "ecs/components/area_light.h"
#include "ecs/components/camera.h"
#include "ecs/components/directional_light.h"
#include "ecs/components/transform.h"
#include "ecs/components/vpl_emitter.h"
#include "runtime/scene/builtin_scenes.h"
#include "runtime/scene/loader_transform.h"
#include "runtime/scene/scene_build.h"
#include "tests/stiff/stiff_support.h"
#include "tests/support/gpu_test.h"

namespace {

using stiff::k_frame_size;
using stiff::k_frame_vpls;
using test::GpuTest;

rt::Scene cornell() {
    auto s = rt::make_builtin_scene("cornell");
    EXPECT_TRUE(s.ok());
    return std::move(*s);
}

void expect_finite(const stiff::FrameError& e) {
    for (const stiff::Frame* f : {&e.lgh, &e.ir}) {
        ASSERT_TRUE(f->out.images.count("indirect"));
        EXPECT_TRUE(stiff::all_finite(f->image("indirect"))) << rt::count_non_finite(f->image("indirect"));
        EXPECT_TRUE(stiff::all_finite(f->out.final)) << rt::count_non_finite(f->out.final);
    }
}

// Energy: every level of the frame's LGH carries the flux of the frame's VPLs (float sums: 1e-4 relative).
void expect_energy(const stiff::FrameError& e) {
    EXPECT_GT(e.vpls, 0u);
    EXPECT_LE(e.level_energy_error, 1e-4) << "an LGH level lost or gained energy: " << e.lgh_summary;
}

// A closed 1 m room (inward faces) with a spot light near the ceiling aimed at `target`, camera in the room.
rt::Scene room_with_spot(glm::vec3 target) {
    rt::Scene s;
    s.name = "room";
    rt::add_mesh_entity(s, std::move(rt::MeshBuilder("room").box({0, 0.5f, 0}, {1, 1, 1}, glm::quat(1, 0, 0, 0), true))
                               .build(),
                        glm::vec3(0.7f));
    stiff::add_spot(s, {0.0f, 0.9f, 0.0f}, target, glm::vec3(5.0f), 0.08f, 0.1f, 3000, 2);
    rt::add_camera(s, {0.35f, 0.6f, 0.45f}, {-0.3f, 0.2f, -0.3f}, 1.4f, 0.01f, 10.0f);
    return s;
}

// VPLs inside a corner: the spot lights the corner where the floor meets two walls, so VPLs on one face sit at
// d -> 0 from receivers on the other two, both cosines far from 0.
TEST_F(GpuTest, StiffVplInsideACorner) {
    const rt::Settings set = stiff::frame_settings("lgh", k_frame_vpls);
    const stiff::FrameError twin = stiff::lgh_vs_ir(ctx(), room_with_spot({0.0f, 0.0f, 0.0f}), k_frame_size, set);
    const stiff::FrameError corner =
        stiff::lgh_vs_ir(ctx(), room_with_spot({-0.5f, 0.0f, -0.5f}), k_frame_size, set);
    expect_finite(corner);
    expect_energy(corner);
    // Bound: 2x Cornell's error (Cornell's corners are the well-behaved case of VPLs near corners); the same room
    // with the spot on the floor centre is printed beside it (it is far more accurate: no corner at all).
    const double cornell = stiff::cornell_yardstick(ctx()).relmse;
    const double bound = 2.0 * cornell;
    stiff::report("vpl-inside-a-corner", corner.relmse, cornell, "cornell", bound);
    stiff::report("vpl-inside-a-corner (twin)", corner.relmse, twin.relmse, "spot on the floor centre", 0.0);
    EXPECT_LE(corner.relmse, bound);
}

// Cornell with its light scaled by 1e-6 and by 1e6: relmse does not depend on the scale, so the error must be
// the unscaled one's, and the indirect light must scale linearly (energy).
TEST_F(GpuTest, StiffAbsoluteIntensitiesOf1eMinus6And1e6) {
    const stiff::FrameError& yard = stiff::cornell_yardstick(ctx());
    const double base_lgh = stiff::image_sum(yard.lgh.image("indirect"));
    const double base_ir = stiff::image_sum(yard.ir.image("indirect"));
    for (float scale : {1e-6f, 1e6f}) {
        rt::Scene s = cornell();
        std::vector<ecs::Entity> lights;
        for (auto [e, al] : s.registry.view<ecs::AreaLight>().each()) lights.push_back(e);
        ASSERT_EQ(lights.size(), 1u);
        ecs::AreaLight al = s.registry.get<ecs::AreaLight>(lights[0]);
        al.radiance *= scale;
        s.registry.replace<ecs::AreaLight>(lights[0], al);
        const stiff::FrameError e = stiff::lgh_vs_ir(ctx(), s, k_frame_size, stiff::frame_settings("lgh", k_frame_vpls));
        expect_finite(e);
        EXPECT_NEAR(stiff::image_sum(e.lgh.image("indirect")) / (double(scale) * base_lgh), 1.0, 1e-3) << scale;
        EXPECT_NEAR(stiff::image_sum(e.ir.image("indirect")) / (double(scale) * base_ir), 1.0, 1e-3) << scale;
        // Bound: 1.05x Cornell's error (+1e-6): the same frame up to float rounding at another exponent.
        const double bound = 1.05 * yard.relmse + 1e-6;
        stiff::report(scale < 1 ? "intensity-1e-6" : "intensity-1e6", e.relmse, yard.relmse, "cornell", bound);
        EXPECT_LE(e.relmse, bound) << scale;
    }
}

// A floor whose vertex normals are degenerate (half of them zero, some flipped so that they cancel inside
// triangles); twin: the same floor with its proper normals. Also VPLs with a zero normal in a raw VPL set.
rt::Scene room_with_floor_normals(bool degenerate) {
    rt::Scene s;
    s.name = degenerate ? "degenerate-normals" : "proper-normals";
    rt::MeshData floor = std::move(rt::MeshBuilder("floor").grid(1.0f, 8, 0.0f)).build();
    if (degenerate)
        for (size_t i = 0; i < floor.normals.size(); ++i) {
            if (i % 2 == 0) floor.normals[i] = glm::vec3(0.0f);
            else if (i % 3 == 0) floor.normals[i] = -floor.normals[i];
        }
    rt::add_mesh_entity(s, std::move(floor), glm::vec3(0.7f));
    rt::add_mesh_entity(s, std::move(rt::MeshBuilder("walls").box({0, 0.5f, 0}, {1.02f, 1, 1.02f}, glm::quat(1, 0, 0, 0),
                                                                   true)).build(),
                        glm::vec3(0.6f));
    stiff::add_spot(s, {0.0f, 0.9f, 0.0f}, {0.1f, 0.0f, 0.1f}, glm::vec3(5.0f), 0.3f, 0.4f, 3000, 2);
    rt::add_camera(s, {0.35f, 0.6f, 0.45f}, {-0.2f, 0.0f, -0.2f}, 1.4f, 0.01f, 10.0f);
    return s;
}

TEST_F(GpuTest, StiffDegenerateNormal) {
    const rt::Settings set = stiff::frame_settings("lgh", k_frame_vpls);
    const stiff::FrameError twin = stiff::lgh_vs_ir(ctx(), room_with_floor_normals(false), k_frame_size, set);
    const stiff::FrameError degen = stiff::lgh_vs_ir(ctx(), room_with_floor_normals(true), k_frame_size, set);
    expect_finite(degen);
    expect_energy(degen);
    // Bound: 2x the same room with proper floor normals.
    const double bound = 2.0 * twin.relmse;
    stiff::report("degenerate-normal (mesh)", degen.relmse, twin.relmse, "proper normals", bound);
    EXPECT_LE(degen.relmse, bound);

    // Raw VPLs, a quarter of them with a zero normal (they emit nothing): finite, energy kept in the levels, and
    // the error within 2x the same cloud with unit normals.
    std::vector<shared::Vpl> vpls =
        stiff::vpl_cloud(4096, {-1.0f, 0.3f, -1.0f}, {1.0f, 1.0f, 1.0f}, glm::vec3(1.0f), 13u);
    const auto g = stiff::receiver_plane(48, 1.2f);
    const stiff::VplSplat vtwin = stiff::splat_vpls(ctx(), vpls, g, {});
    for (size_t i = 0; i < vpls.size(); i += 4) vpls[i].normal = glm::vec3(0.0f);
    const stiff::VplSplat v = stiff::splat_vpls(ctx(), vpls, g, {});
    EXPECT_TRUE(stiff::all_finite(v.lgh));
    EXPECT_LE(v.max_level_energy_error, 1e-4);
    // Bound: 4x: a zero-normal VPL emits nothing but still pulls its grid lights' luminance-weighted centres and
    // spreads (shaders/shared/lgh.h, lgh_make_light), so the emitting VPLs' lights are misplaced (measured 3.2x).
    const double vbound = 4.0 * vtwin.relmse;
    stiff::report("degenerate-normal (vpls)", v.relmse, vtwin.relmse, "unit-normal VPL cloud", vbound);
    EXPECT_LE(v.relmse, vbound);
}

// Geometry but zero VPLs: the only light is a spot aimed at the open sky above a floor, so every path escapes.
// The indirect light is exactly 0 and the frame equals the direct-only frame.
TEST_F(GpuTest, StiffZeroVpls) {
    rt::Scene s;
    s.name = "no-vpls";
    rt::add_mesh_entity(s, std::move(rt::MeshBuilder("floor").grid(4.0f, 4, 0.0f)).build(), glm::vec3(0.7f));
    stiff::add_spot(s, {0.0f, 1.0f, 0.0f}, {0.0f, 5.0f, 0.0f}, glm::vec3(10.0f), 0.3f, 0.4f, 1000, 2);
    rt::add_camera(s, {0.0f, 1.5f, 3.0f}, {0.0f, 0.0f, 0.0f}, 1.0f, 0.05f, 100.0f);
    const stiff::Frame direct = stiff::render_frame(ctx(), s, k_frame_size, stiff::frame_settings("direct", 0));
    for (const char* gi : {"lgh", "ir"}) {
        const stiff::Frame f = stiff::render_frame(ctx(), s, k_frame_size, stiff::frame_settings(gi, 0), {"vpls"});
        ASSERT_TRUE(f.out.images.count("indirect")) << gi;
        ASSERT_TRUE(f.out.buffers.count("vpls")) << gi;
        EXPECT_EQ(f.out.buffers.at("vpls").count, 0u) << gi;
        EXPECT_TRUE(stiff::all_finite(f.out.final)) << gi;
        const double err = stiff::image_max_abs(f.image("indirect"));
        stiff::report(std::string("zero-vpls (") + gi + ")", err, 0.0, "analytic: 0", 0.0);
        EXPECT_EQ(err, 0.0) << gi;
        ASSERT_EQ(f.out.final.rgba.size(), direct.out.final.rgba.size());
        double diff = 0;
        for (size_t i = 0; i < f.out.final.rgba.size(); ++i)
            diff = std::max(diff, double(std::abs(f.out.final.rgba[i] - direct.out.final.rgba[i])));
        EXPECT_LE(diff, 1e-6) << gi << ": the frame must equal the direct-only frame";
    }
}

// The eye inside many light volumes: Cornell's camera inside the box, 3 cm over the floor.
TEST_F(GpuTest, StiffCameraInsideALightVolume) {
    const stiff::FrameError& yard = stiff::cornell_yardstick(ctx());
    rt::Scene s = cornell();
    ecs::Transform tr = s.registry.get<ecs::Transform>(s.camera);
    tr.position = glm::vec3(0.278f, 0.03f, 0.05f);
    s.registry.replace<ecs::Transform>(s.camera, tr);
    const stiff::FrameError e = stiff::lgh_vs_ir(ctx(), s, k_frame_size, stiff::frame_settings("lgh", k_frame_vpls));
    expect_finite(e);
    expect_energy(e);
    // Bound: 3x Cornell's error from its published camera: from 3 cm over the floor the view is the floor near
    // the blocks' bases and the wall corners, the hardest receivers (measured 2.15x).
    const double bound = 3.0 * yard.relmse;
    stiff::report("camera-inside-light-volume", e.relmse, yard.relmse, "cornell", bound);
    EXPECT_LE(e.relmse, bound);
}

// One shadow sample per pixel with alpha = 4 (few, very wide blends: each sample stands for many lights).
TEST_F(GpuTest, StiffOneShadowSampleWithAlpha4) {
    const stiff::FrameError& yard = stiff::cornell_yardstick(ctx());
    rt::Settings set = stiff::frame_settings("lgh", k_frame_vpls);
    ASSERT_TRUE(set.set("shadow.samples", "1").ok());
    ASSERT_TRUE(set.set("lgh.alpha", "4").ok());
    const stiff::FrameError e = stiff::lgh_vs_ir(ctx(), cornell(), k_frame_size, set);
    expect_finite(e);
    expect_energy(e);
    // Bound: 2x Cornell's error at k = 4, alpha = 1 (a quarter of the samples; the ratio estimator's filter
    // spreads them, and alpha = 4 makes the unshadowed splat nearly exact).
    const double bound = 2.0 * yard.relmse;
    stiff::report("one-shadow-sample-alpha-4", e.relmse, yard.relmse, "cornell k=4 alpha=1", bound);
    EXPECT_LE(e.relmse, bound);
}

}  // namespace
