// Terrain generation and loading (runtime/scene/terrain.h), the animated height field, the built-in `terrain`
// scene, and the terrain part of the snapshot (render/snapshot/extract_terrain.cpp) with its change flags and
// the environment's SH projection.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <filesystem>

#include "ecs/components/terrain.h"
#include "render/bvh/traverse_cpu.h"
#include "render/scene_geometry.h"
#include "render/snapshot/extract.h"
#include "runtime/scene/builtin_scenes.h"
#include "runtime/scene/terrain_scene.h"
#include "shared/heightfield_sh.h"
#include "tests/support/test_paths.h"
#include "tests/unit/heightfield/quadrature.h"
#include "tests/unit/heightfield/terrain_scenes.h"

namespace {

TEST(Terrain, MeshIsTheTriangulatedHeightFieldWithCentralDifferenceNormals) {
    rt::HeightFieldData h = rt::flat_height_field(5, 4);
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 5; ++i) h.heights[size_t(j) * 5 + i] = 0.5f * float(i);  // a slope along x
    const rt::MeshData m = rt::terrain_mesh(h, 2.0f, 3.0f, "slope");
    ASSERT_EQ(m.positions.size(), 20u);
    ASSERT_EQ(m.triangles.size(), 2u * 4u * 3u);
    EXPECT_EQ(m.positions[7], glm::vec3(4.0f, 1.5f * 2.0f, 2.0f));  // sample (2, 1): h = 1 x scale 3
    // dh/dx = 0.5 * 3 / 2 = 0.75 per metre: normal ∝ (-0.75, 1, 0).
    const glm::vec3 expect = glm::normalize(glm::vec3(-0.75f, 1.0f, 0.0f));
    for (const glm::vec3& n : m.normals) EXPECT_NEAR(glm::length(n - expect), 0.0f, 1e-6f);
    for (const glm::uvec3& t : m.triangles) {
        const glm::vec3 g = glm::cross(m.positions[t.y] - m.positions[t.x], m.positions[t.z] - m.positions[t.x]);
        EXPECT_GT(g.y, 0.0f);  // faces +Y
    }
    EXPECT_EQ(m.uvs.front(), glm::vec2(0.0f));
    EXPECT_EQ(m.uvs.back(), glm::vec2(1.0f));

    rt::HeightFieldData h2 = h;
    h2.heights[7] = 4.0f;
    const rt::MeshData m2 = rt::refresh_terrain_mesh(m, h2, 2.0f, 3.0f);
    EXPECT_EQ(m2.triangles, m.triangles);
    EXPECT_EQ(m2.revision, m.revision + 1);
    EXPECT_EQ(m2.positions[7].y, 12.0f);
}

TEST(Terrain, GeneratedHeightsAreDeterministicAndBounded) {
    rt::TerrainNoise n;
    n.seed = 4;
    n.ridge = 0.6f;
    n.amplitude = 2.0f;
    const rt::HeightFieldData a = rt::generate_height_field(40, 30, n), b = rt::generate_height_field(40, 30, n);
    EXPECT_EQ(a.heights, b.heights);
    float lo = 1e9f, hi = -1e9f;
    for (float v : a.heights) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    EXPECT_GE(lo, 0.0f);
    EXPECT_LE(hi, 2.0f);
    EXPECT_GT(hi - lo, 0.3f);  // not flat
    n.seed = 5;
    EXPECT_NE(rt::generate_height_field(40, 30, n).heights, a.heights);
}

TEST(Terrain, LoadsSixteenBitPngAndExrAsStored) {
    const std::string dir = test::temp_dir();
    const std::string png = dir + "/heights16.png", exr = dir + "/heights.exr";
    const int w = 7, h = 5;
    std::vector<uint16_t> v16(size_t(w) * h);
    std::vector<float> vf(size_t(w) * h);
    for (size_t i = 0; i < v16.size(); ++i) {
        v16[i] = uint16_t(i * 1000);
        vf[i] = 0.25f * float(i);
    }
    {
        auto out = OIIO::ImageOutput::create(png);
        ASSERT_TRUE(out);
        ASSERT_TRUE(out->open(png, OIIO::ImageSpec(w, h, 1, OIIO::TypeDesc::UINT16)));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT16, v16.data()));
        out->close();
        auto out2 = OIIO::ImageOutput::create(exr);
        ASSERT_TRUE(out2);
        ASSERT_TRUE(out2->open(exr, OIIO::ImageSpec(w, h, 1, OIIO::TypeDesc::FLOAT)));
        ASSERT_TRUE(out2->write_image(OIIO::TypeDesc::FLOAT, vf.data()));
        out2->close();
    }
    auto a = rt::load_height_field(png);
    ASSERT_TRUE(a.ok()) << a.error().message;
    EXPECT_EQ(a->width, w);
    EXPECT_EQ(a->depth, h);
    for (size_t i = 0; i < v16.size(); ++i) EXPECT_NEAR(a->heights[i], float(v16[i]) / 65535.0f, 1e-6f);
    auto b = rt::load_height_field(exr);
    ASSERT_TRUE(b.ok()) << b.error().message;
    EXPECT_EQ(b->heights, vf);

    auto missing = rt::load_height_field(dir + "/nope.png");
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(missing.error().message.find("nope.png"), std::string::npos);
}

TEST(Terrain, AddTerrainRejectsBadInputWithItsName) {
    rt::Scene s;
    s.name = "test";
    rt::TerrainDesc d;
    d.name = "hills";
    auto bad = rt::add_terrain(s, rt::flat_height_field(1, 8), d);
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message.find("hills"), std::string::npos);
    rt::HeightFieldData nan = rt::flat_height_field(4, 4);
    nan.heights[5] = std::nanf("");
    auto bad2 = rt::add_terrain(s, nan, d);
    ASSERT_FALSE(bad2.ok());
    EXPECT_NE(bad2.error().message.find("not finite"), std::string::npos);
    d.cell_size = 0.0f;
    EXPECT_FALSE(rt::add_terrain(s, rt::flat_height_field(4, 4), d).ok());
}

// The animation system replaces heights and mesh (same topology, higher revisions) and marks the Terrain
// changed; extract then flags the terrain as changed, and not when nothing moved.
TEST(Terrain, AnimationReplacesHeightsAndMeshAndExtractSeesIt) {
    rt::TerrainSceneOptions opt;
    opt.samples = 33;
    rt::Scene scene = rt::make_terrain_scene(opt);
    render::Extractor ex;
    render::ExtractRequest req;
    req.width = req.height = 16;
    auto s0 = ex.extract(scene, req);
    ASSERT_TRUE(s0.ok()) << s0.error().message;
    ASSERT_EQ(s0->terrains.size(), 1u);
    EXPECT_TRUE(s0->terrains[0].changed);
    EXPECT_TRUE(s0->environment.present);
    EXPECT_TRUE(s0->environment.changed);
    const rt::MeshData* mesh0 = s0->meshes[s0->instances[s0->terrains[0].instance].mesh].get();

    ecs::FrameContext fc;  // time 0: the heights are already those of t = 0
    rt::animate_terrain(scene, fc);
    auto s1 = ex.extract(scene, req);
    ASSERT_TRUE(s1.ok());
    EXPECT_FALSE(s1->terrains[0].changed);
    EXPECT_FALSE(s1->environment.changed);
    EXPECT_FALSE(s1->changed.geometry);

    fc = fc.next(0.5);
    rt::animate_terrain(scene, fc);
    auto s2 = ex.extract(scene, req);
    ASSERT_TRUE(s2.ok());
    EXPECT_TRUE(s2->terrains[0].changed);
    EXPECT_TRUE(s2->changed.geometry);
    EXPECT_EQ(s2->terrains[0].heights_revision, s0->terrains[0].heights_revision + 1);
    const rt::MeshData* mesh2 = s2->meshes[s2->instances[s2->terrains[0].instance].mesh].get();
    EXPECT_EQ(mesh2->revision, mesh0->revision + 1);
    EXPECT_EQ(mesh2->triangles, mesh0->triangles);
    EXPECT_NE(mesh2->positions, mesh0->positions);
}

// S4's refit path for the animated terrain: frames whose heights change keep the terrain's BVH (same mesh
// slot, same node count: refitted, not rebuilt), and the refitted BVH answers rays exactly like a BVH built
// from scratch over the new positions, and not like the old one.
TEST(Terrain, AnimatedTerrainBvhIsRefittedNotRebuilt) {
    rt::TerrainSceneOptions opt;
    opt.samples = 33;
    rt::Scene scene = rt::make_terrain_scene(opt);
    render::Extractor ex;
    render::ExtractRequest req;
    req.width = req.height = 16;
    render::SceneGeometry geo;
    auto prev = ex.extract(scene, req);
    ASSERT_TRUE(prev.ok()) << prev.error().message;
    ASSERT_TRUE(geo.update(*prev).ok());
    ASSERT_EQ(geo.scene().mesh_count(), 1u);
    const uint32_t nodes = geo.scene().mesh_bvh(0).node_count();
    const uint64_t mesh_version = geo.scene().mesh_version();
    const float extent = opt.cell_size * float(opt.samples - 1);

    // Vertical rays down onto the terrain at hashed points.
    std::vector<shared::Ray> rays;
    for (uint32_t i = 0; i < 256; ++i) {
        const float u = float((i * 2654435761u) >> 8) / float(1u << 24), v = float((i * 40503u + 17u) % 1021u) / 1021.0f;
        shared::Ray r{};
        r.origin = glm::vec3(u * extent, 1000.0f, v * extent);
        r.tmin = 0.0f;
        r.dir = glm::vec3(0.0f, -1.0f, 0.0f);
        r.tmax = 1e4f;
        rays.push_back(r);
    }
    ecs::FrameContext fc;
    for (int frame = 1; frame <= 3; ++frame) {
        const auto before = render::bvh::trace_flat(geo.scene(), rays, false);
        fc = fc.next(0.5);
        rt::animate_terrain(scene, fc);
        auto snap = ex.extract(scene, req);
        ASSERT_TRUE(snap.ok()) << snap.error().message;
        ASSERT_TRUE(snap->changed.geometry);
        ASSERT_TRUE(geo.update(*snap).ok());
        prev = std::move(snap);  // (held until the next update: the renderer's geometry keeps the mesh it built)
        EXPECT_EQ(geo.scene().mesh_count(), 1u) << "frame " << frame << ": the terrain's BVH was rebuilt";
        EXPECT_EQ(geo.scene().mesh_bvh(0).node_count(), nodes) << "frame " << frame;
        EXPECT_EQ(geo.scene().mesh_version(), mesh_version + uint64_t(frame)) << "frame " << frame;

        // A BVH built from scratch over the new positions.
        const rt::MeshData& m = *prev->meshes[prev->instances[prev->terrains[0].instance].mesh];
        render::bvh::Scene fresh;
        render::bvh::TriangleMesh tm;
        tm.name = "fresh";
        tm.positions = m.positions;
        tm.indices = m.triangles;
        auto idx = fresh.add_mesh(std::move(tm));
        ASSERT_TRUE(idx.ok()) << idx.error().message;
        ASSERT_TRUE(fresh.set_instances({render::bvh::Instance{*idx, render::bvh::Transform3x4::from_mat4(prev->instances[0].world), 0u}}).ok());
        const auto got = render::bvh::trace_flat(geo.scene(), rays, false);
        const auto want = render::bvh::trace_flat(fresh, rays, false);
        int moved = 0;
        for (size_t i = 0; i < rays.size(); ++i) {
            ASSERT_NE(want[i].prim, shared::k_no_hit) << i;
            EXPECT_EQ(got[i].prim, want[i].prim) << "frame " << frame << " ray " << i;
            EXPECT_NEAR(got[i].t, want[i].t, 1e-4f) << "frame " << frame << " ray " << i;
            if (std::abs(before[i].t - want[i].t) > 1e-3f) ++moved;
        }
        EXPECT_GT(moved, 128) << "frame " << frame << ": the heights should have moved under most rays";
    }
}

TEST(Terrain, BuiltinTerrainSceneIsListed) {
    const auto names = rt::builtin_scene_names();
    EXPECT_NE(std::find(names.begin(), names.end(), "terrain"), names.end());
    auto scene = rt::make_builtin_scene("terrain");
    ASSERT_TRUE(scene.ok());
    EXPECT_EQ(scene->registry.storage<ecs::Terrain>().size(), 1u);
    EXPECT_EQ(scene->assets.height_fields[0]->width, 256);
}

// The environment's SH projection against independent quadrature (uniform upper hemisphere: y_i = ∫_{s>0} Y_i),
// a constant environment under rotation (only y_0), and the overcast sky's zonal coefficients.
TEST(Terrain, EnvironmentShProjection) {
    render::EnvironmentSnapshot env;
    env.present = true;
    env.kind = ecs::Environment::Kind::uniform;
    env.sky = glm::vec3(2.0f);
    env.ground = glm::vec3(0.0f);
    const auto sh = render::project_environment_sh(env, glm::mat3(1.0f));
    std::vector<double> x, w;
    hftest::gauss_legendre(32, 0.0, 1.0, x, w);
    for (int i = 0; i < 16; ++i) {
        double ref = 0.0;
        for (size_t a = 0; a < x.size(); ++a)
            for (int k = 0; k < 64; ++k) {
                const double phi = 2.0 * hftest::k_pi * (k + 0.5) / 64, c = std::sqrt(1.0 - x[a] * x[a]);
                ref += w[a] * (2.0 * hftest::k_pi / 64) * 2.0 *
                       shared::hf_sh_eval(glm::vec3(float(c * std::cos(phi)), float(c * std::sin(phi)), float(x[a]))).c[i];
            }
        EXPECT_NEAR(sh[size_t(i)].x, ref, 1e-4) << i;
    }
    env.ground = env.sky;  // constant everywhere: rotation-invariant, only the l = 0 term
    const glm::mat3 rot = glm::mat3_cast(glm::angleAxis(0.7f, glm::normalize(glm::vec3(1, 2, 3))));
    const auto c = render::project_environment_sh(env, rot);
    EXPECT_NEAR(c[0].x, 2.0 * std::sqrt(4.0 * hftest::k_pi), 1e-4);
    for (int i = 1; i < 16; ++i) EXPECT_NEAR(c[size_t(i)].x, 0.0, 1e-4) << i;
    // Overcast: L = Lz (1 + 2 s)/3 for s > 0: y_0 = Lz·0.282095·2π·(1/3)(1 + 1) = Lz·0.282095·4π/3.
    env.kind = ecs::Environment::Kind::overcast;
    env.ground = glm::vec3(0.0f);
    const auto o = render::project_environment_sh(env, glm::mat3(1.0f));
    EXPECT_NEAR(o[0].x, 2.0 * 0.282094792 * 4.0 * hftest::k_pi / 3.0, 1e-4);
    EXPECT_NEAR(o[1].x, 0.0, 1e-5);
    EXPECT_NEAR(o[3].x, 0.0, 1e-5);
}

TEST(Terrain, ExtractRejectsNonUniformHorizontalScale) {
    rt::Scene s = hftest::terrain_test_scene(rt::flat_height_field(8, 8));
    for (auto [e, t, tf] : s.registry.view<ecs::Terrain, ecs::Transform>().each()) {
        (void)t;
        (void)tf;
        s.registry.patch<ecs::Transform>(e, [](ecs::Transform& x) { x.scale = glm::vec3(1.0f, 1.0f, 2.0f); });
    }
    render::Extractor ex;
    auto snap = ex.extract(s, render::ExtractRequest{});
    ASSERT_FALSE(snap.ok());
    EXPECT_NE(snap.error().message.find("scale"), std::string::npos);
}

}  // namespace
