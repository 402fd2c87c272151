// Stiff cases (issue Q1): a 1e6 dynamic range between two rooms, a scene of extent 1e4 with centimetre detail and a
// grazing light. Their energy check first failed because the renderer exported the LGH after a storage refit had
// discarded it (render/gpu_renderer.cpp now reads it before fit()). The dynamic-range scene's dividing wall is one
// two-sided quad: every level-1 cell along it holds VPLs of both rooms. Until the grid lights kept their normals'
// absolute components (shaders/shared/lgh_splat.h, lgh_emission_cosine) such a cell's opposite normals cancelled and
// the dim room came out black (relmse 0.9996, its equal-lights twin 0.58). Known limit kept visible here: at the
// default lgh.min_level 1 those level-1 lights, centred in the bright room, still carry the dim room's light near
// the wall, so the dim half's error is about 4x its twin's; with lgh.min_level 0 (raw VPLs near the receiver) it is
// within 2x.
#include <gtest/gtest.h>

#include <cmath>

#include "ecs/components/directional_light.h"
#include "ecs/components/transform.h"
#include "ecs/components/vpl_emitter.h"
#include "runtime/scene/loader_transform.h"
#include "runtime/scene/scene_build.h"
#include "tests/stiff/stiff_support.h"
#include "tests/support/gpu_test.h"

namespace {

using stiff::k_frame_size;
using stiff::k_frame_vpls;
using test::GpuTest;

void expect_finite(const stiff::FrameError& e) {
    for (const stiff::Frame* f : {&e.lgh, &e.ir}) {
        ASSERT_TRUE(f->out.images.count("indirect"));
        EXPECT_TRUE(stiff::all_finite(f->image("indirect"))) << rt::count_non_finite(f->image("indirect"));
        EXPECT_TRUE(stiff::all_finite(f->out.final)) << rt::count_non_finite(f->out.final);
    }
}

void expect_energy(const stiff::FrameError& e) {
    EXPECT_GT(e.vpls, 0u);
    EXPECT_LE(e.level_energy_error, 1e-4) << "an LGH level lost or gained energy: " << e.lgh_summary;
}

// Two rooms split by a tall wall, one point light in each: intensity 1 and `ratio`. The error of each half
// against the same scene with equal lights.
rt::Scene two_rooms(float bright) {
    rt::Scene s;
    s.name = "two-rooms";
    rt::add_mesh_entity(s, std::move(rt::MeshBuilder("floor").grid(8.0f, 8, 0.0f)).build(), glm::vec3(0.7f));
    rt::add_mesh_entity(s, std::move(rt::MeshBuilder("wall").quad({0, 0, -4}, {0, 0, 4}, {0, 4, 4}, {0, 4, -4})).build(),
                        glm::vec3(0.7f));
    stiff::add_point(s, {-2.0f, 1.0f, 0.0f}, glm::vec3(1.0f), 2000, 2);
    stiff::add_point(s, {2.0f, 1.0f, 0.0f}, glm::vec3(bright), 2000, 2);
    rt::add_camera(s, {0.0f, 9.0f, 4.0f}, {0.0f, 0.0f, 0.0f}, 1.0f, 0.05f, 100.0f);
    return s;
}

std::vector<uint8_t> half_mask(const stiff::Frame& f, bool left) {
    const rt::Image& pos = f.image("gbuffer.position");
    std::vector<uint8_t> m(pos.pixel_count(), 0);
    for (size_t i = 0; i < m.size(); ++i)
        m[i] = pos.rgba[i * 4 + 3] > 0.0f && (left ? pos.rgba[i * 4] < -0.1f : pos.rgba[i * 4] > 0.1f);
    return m;
}

// Each half's error against the same scene with equal lights (the dim room's light must survive next to 1e6 times
// more). Bounds, as multiples of the twin's error: `dim` and `bright` (measured at min_level 1: 3.7 and 1.9; at
// min_level 0: 1.5 and 1.2; k = 16 shadow samples changes neither, so it is not noise).
void two_rooms_case(render::vk::Context& ctx, const rt::Settings& set, const std::string& label, double dim_factor,
                    double bright_factor) {
    const rt::Scene even = two_rooms(1.0f), stiff_scene = two_rooms(1e6f);
    const stiff::Frame probe = stiff::render_frame(ctx, even, k_frame_size, set);
    const std::vector<uint8_t> dim = half_mask(probe, true), bright = half_mask(probe, false);
    const stiff::FrameError twin_dim = stiff::lgh_vs_ir(ctx, even, k_frame_size, set, &dim);
    const stiff::FrameError twin_bright = stiff::lgh_vs_ir(ctx, even, k_frame_size, set, &bright);
    const stiff::FrameError e_dim = stiff::lgh_vs_ir(ctx, stiff_scene, k_frame_size, set, &dim);
    const stiff::FrameError e_bright = stiff::lgh_vs_ir(ctx, stiff_scene, k_frame_size, set, &bright);
    expect_finite(e_dim);
    expect_energy(e_bright);
    const double bound_dim = dim_factor * twin_dim.relmse, bound_bright = bright_factor * twin_bright.relmse;
    stiff::report("dynamic-range-1e6" + label + " (dim half)", e_dim.relmse, twin_dim.relmse, "equal lights, dim half",
                  bound_dim);
    stiff::report("dynamic-range-1e6" + label + " (bright half)", e_bright.relmse, twin_bright.relmse,
                  "equal lights, bright half", bound_bright);
    EXPECT_LE(e_dim.relmse, bound_dim);
    EXPECT_LE(e_bright.relmse, bound_bright);
}

TEST_F(GpuTest, StiffDynamicRangeOfAMillionBetweenTwoLights) {
    two_rooms_case(ctx(), stiff::frame_settings("lgh", k_frame_vpls), "", 5.0, 3.0);
}

TEST_F(GpuTest, StiffDynamicRangeOfAMillionBetweenTwoLightsRawVplsNearTheReceiver) {
    rt::Settings set = stiff::frame_settings("lgh", k_frame_vpls);
    ASSERT_TRUE(set.set("lgh.min_level", "0").ok());
    two_rooms_case(ctx(), set, ", lgh.min_level 0", 2.0, 2.0);
}

// A small room (0.2 m, a 1 cm block on its floor) 4 km from the origin on a 10 km ground: float32 spacing there
// is 0.5 mm, the block 20 of it. The twin is the same room at the origin without the ground.
rt::Scene small_room(glm::vec3 at, bool ground) {
    rt::Scene s;
    s.name = ground ? "far-room" : "room-at-origin";
    if (ground)
        rt::add_mesh_entity(s, std::move(rt::MeshBuilder("ground").grid(1e4f, 4, -0.001f)).build(), glm::vec3(0.5f));
    rt::add_mesh_entity(s, std::move(rt::MeshBuilder("room").box(at + glm::vec3(0, 0.1f, 0), glm::vec3(0.2f),
                                                                 glm::quat(1, 0, 0, 0), true)).build(),
                        glm::vec3(0.7f));
    rt::add_mesh_entity(s, std::move(rt::MeshBuilder("block").box(at + glm::vec3(0.03f, 0.005f, 0.0f), glm::vec3(0.01f)))
                               .build(),
                        glm::vec3(0.7f));
    stiff::add_spot(s, at + glm::vec3(0.0f, 0.18f, 0.0f), at, glm::vec3(0.05f), 0.3f, 0.4f, 3000, 2);
    rt::add_camera(s, at + glm::vec3(0.07f, 0.12f, 0.09f), at + glm::vec3(-0.05f, 0.02f, -0.05f), 1.4f, 0.001f, 10.0f);
    return s;
}

TEST_F(GpuTest, StiffSceneOfExtent1e4WithCentimetreDetail) {
    const rt::Settings set = stiff::frame_settings("lgh", k_frame_vpls);
    const stiff::FrameError twin = stiff::lgh_vs_ir(ctx(), small_room(glm::vec3(0.0f), false), k_frame_size, set);
    const stiff::FrameError far = stiff::lgh_vs_ir(ctx(), small_room({4000.0f, 0.0f, 4000.0f}, true), k_frame_size, set);
    expect_finite(far);
    expect_energy(far);
    // Bound: 2x the same room at the origin without the ground.
    const double bound = 2.0 * twin.relmse;
    stiff::report("extent-1e4-detail-1e-2", far.relmse, twin.relmse, "same room at the origin", bound);
    EXPECT_LE(far.relmse, bound);
}

// A sun at 89.5 degrees from the floor's normal (grazing) lighting a floor and a wall; twin: 45 degrees.
rt::Scene sun_floor_wall(float zenith) {
    rt::Scene s;
    s.name = "sun-floor-wall";
    rt::add_mesh_entity(s, std::move(rt::MeshBuilder("floor").grid(4.0f, 4, 0.0f)).build(), glm::vec3(0.7f));
    rt::add_mesh_entity(s, std::move(rt::MeshBuilder("wall").quad({-2, 0, -2}, {2, 0, -2}, {2, 2, -2}, {-2, 2, -2})).build(),
                        glm::vec3(0.7f));
    ecs::Entity sun = s.registry.create();
    ecs::Transform t;
    // Light travels along (sin z, -cos z, 0): across the floor, parallel to the wall.
    const glm::dvec3 dir(std::sin(double(zenith)), -std::cos(double(zenith)), 0.0);
    t.rotation = rt::loader::look_rotation(dir, glm::dvec3(0, 0, 1));
    s.registry.emplace<ecs::Transform>(sun, t);
    s.registry.emplace<ecs::DirectionalLight>(sun, ecs::DirectionalLight{glm::vec3(3.0f), 0.0f});
    ecs::VplEmitter em;
    em.path_budget = 3000;
    em.max_bounces = 2;
    s.registry.emplace<ecs::VplEmitter>(sun, em);
    rt::add_camera(s, {0.0f, 1.5f, 3.0f}, {0.0f, 0.3f, -1.0f}, 1.2f, 0.05f, 100.0f);
    return s;
}

TEST_F(GpuTest, StiffGrazingLight) {
    const rt::Settings set = stiff::frame_settings("lgh", k_frame_vpls);
    const float deg = 3.14159265f / 180.0f;
    const stiff::FrameError twin = stiff::lgh_vs_ir(ctx(), sun_floor_wall(45.0f * deg), k_frame_size, set);
    const stiff::FrameError grazing = stiff::lgh_vs_ir(ctx(), sun_floor_wall(89.5f * deg), k_frame_size, set);
    expect_finite(grazing);
    expect_energy(grazing);
    // Bound: 2x the same scene under a 45-degree sun.
    const double bound = 2.0 * twin.relmse;
    stiff::report("grazing-light", grazing.relmse, twin.relmse, "45-degree sun", bound);
    EXPECT_LE(grazing.relmse, bound);
}

}  // namespace
