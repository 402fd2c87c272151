// Height-field GI on the GPU (render/passes/heightfield*) against the CPU mirror (render/cpu/heightfield_cpu)
// from the same snapshot: the terrain's sky and indirect terms and the final image; with sub-sampling and two
// bounces; the SH buffers are kept across frames and rebuilt only when the terrain changes; scenes without
// terrain have no height-field pass.
#include <gtest/gtest.h>

#include <cstdio>

#include "render/snapshot/extract.h"
#include "runtime/scene/builtin_scenes.h"
#include "runtime/scene/terrain.h"
#include "runtime/scene/terrain_scene.h"
#include "tests/support/gpu_test.h"
#include "tests/support/render_test.h"

namespace {

using test::GpuTest;

const std::vector<std::string> k_stages = {"terrain.gi", "terrain.sky", "terrain.indirect"};

render::FrameRequest request() {
    render::FrameRequest req;
    req.exports = {"gbuffer.ids", "terrain.gi", "terrain.sky", "terrain.indirect"};
    return req;
}

bool ran(const render::FrameOutputs& out, const std::string& pass) {
    for (const auto& p : out.passes)
        if (p.name == pass) return true;
    return false;
}

// The CPU mirror stages take the GPU's G-buffer as their input (DESIGN.md §2: each stage compared in
// isolation), so the comparison is not blurred where rasterisation and ray casting see different surfaces
// (terrain occludes itself: silhouettes inside one instance).
void expect_mirror(render::vk::Context& ctx, const render::FrameSnapshot& snap, double max_relmse, bool key = false) {
    auto gpu = render::GpuRenderer::create(ctx);
    ASSERT_TRUE(gpu.ok());
    render::FrameRequest req = request();
    if (key) req.exports.push_back("terrain.key");
    for (const char* st : {"gbuffer.position", "gbuffer.normal", "gbuffer.albedo", "gbuffer.emission", "gbuffer.motion"})
        req.exports.push_back(st);
    auto g = (*gpu)->render(snap, req);
    ASSERT_TRUE(g.ok()) << g.error().message;
    render::cpu::GBufferImages gb;
    gb.ids = g->images.at("gbuffer.ids");
    gb.position = g->images.at("gbuffer.position");
    gb.normal = g->images.at("gbuffer.normal");
    gb.albedo = g->images.at("gbuffer.albedo");
    gb.emission = g->images.at("gbuffer.emission");
    gb.motion = g->images.at("gbuffer.motion");
    render::cpu::StageInputs inputs;
    inputs.gbuffer = &gb;
    render::cpu::CpuRenderer cpu;
    auto c = cpu.render(snap, req, inputs);
    ASSERT_TRUE(c.ok()) << c.error().message;
    std::vector<uint8_t> mask(gb.ids.pixel_count());
    size_t terrain = 0;
    for (size_t i = 0; i < mask.size(); ++i) terrain += mask[i] = gb.ids.rgba[i * 4] == float(snap.terrains[0].instance + 1);
    EXPECT_GT(terrain, mask.size() / 4);
    std::vector<std::string> stages = k_stages;
    if (key) stages.push_back("terrain.key");
    for (const std::string& stage : stages) {
        const double e = test::masked_relmse(g->images.at(stage), c->images.at(stage), mask);
        std::printf("%-18s relmse %.3g\n", stage.c_str(), e);
        EXPECT_LE(e, max_relmse) << stage;
    }
    const double e = test::masked_relmse(g->final, c->final, mask);
    std::printf("%-18s relmse %.3g\n", "final", e);
    EXPECT_LE(e, max_relmse);
    EXPECT_TRUE(ran(*g, "heightfield-visibility"));
    EXPECT_TRUE(ran(*g, "heightfield-shade"));
}

render::FrameSnapshot terrain_snapshot(int samples, int size) {
    rt::TerrainSceneOptions opt;
    opt.samples = samples;
    opt.cell_size = 0.5f * 255.0f / float(samples - 1);  // the same extent as the full scene
    const rt::Scene scene = rt::make_terrain_scene(opt);
    test::RenderSetup setup;
    setup.width = setup.height = size;
    auto snap = test::snapshot_of(scene, setup);
    EXPECT_TRUE(snap.ok()) << snap.error().message;
    return std::move(*snap);
}

TEST_F(GpuTest, TerrainGiGpuMatchesCpu) { expect_mirror(ctx(), terrain_snapshot(65, 80), 1e-4); }

TEST_F(GpuTest, TerrainGiGpuMatchesCpuSubsampledTwoBounces) {
    render::FrameSnapshot snap = terrain_snapshot(65, 80);
    snap.terrains[0].gi.subsample = 2;
    snap.terrains[0].gi.bounces = 2;
    snap.terrains[0].gi.azimuths = 16;
    snap.terrains[0].gi.samples_per_level = 1;
    snap.terrains[0].gi.key_azimuths = 3;
    expect_mirror(ctx(), snap, 1e-4, true);
}

TEST_F(GpuTest, TerrainGiSkyOnlyHasNoIndirect) {
    render::FrameSnapshot snap = terrain_snapshot(33, 48);
    snap.terrains[0].gi.bounces = 0;
    auto gpu = render::GpuRenderer::create(ctx());
    ASSERT_TRUE(gpu.ok());
    auto g = (*gpu)->render(snap, request());
    ASSERT_TRUE(g.ok()) << g.error().message;
    const rt::Image& ind = g->images.at("terrain.indirect");
    for (size_t i = 0; i < ind.pixel_count(); ++i)
        for (int k = 0; k < 3; ++k) ASSERT_EQ(ind.rgba[i * 4 + k], 0.0f);
    double sky = 0.0;
    const rt::Image& sk = g->images.at("terrain.sky");
    for (size_t i = 0; i < sk.pixel_count(); ++i) sky += sk.rgba[i * 4];
    EXPECT_GT(sky, 0.0);
}

// The SH buffers survive frames: a second frame of an unchanged terrain runs only the shading pass and gives
// the same image; a frame of the animation (heights changed) rebuilds.
TEST_F(GpuTest, TerrainGiIsRebuiltOnlyWhenTheTerrainChanges) {
    rt::TerrainSceneOptions opt;
    opt.samples = 33;
    rt::Scene scene = rt::make_terrain_scene(opt);
    render::Extractor ex;
    render::ExtractRequest req;
    req.width = req.height = 48;
    auto gpu = render::GpuRenderer::create(ctx());
    ASSERT_TRUE(gpu.ok());
    auto s0 = ex.extract(scene, req);
    ASSERT_TRUE(s0.ok());
    auto f0 = (*gpu)->render(*s0, request());
    ASSERT_TRUE(f0.ok()) << f0.error().message;
    EXPECT_TRUE(ran(*f0, "heightfield-visibility"));
    req.frame = 1;
    auto s1 = ex.extract(scene, req);  // nothing moved
    ASSERT_TRUE(s1.ok());
    EXPECT_FALSE(s1->terrains[0].changed);
    auto f1 = (*gpu)->render(*s1, request());
    ASSERT_TRUE(f1.ok()) << f1.error().message;
    EXPECT_FALSE(ran(*f1, "heightfield-visibility"));
    EXPECT_FALSE(ran(*f1, "heightfield-indirect.1"));
    EXPECT_TRUE(ran(*f1, "heightfield-shade"));
    EXPECT_EQ(f1->images.at("terrain.gi").rgba, f0->images.at("terrain.gi").rgba);

    ecs::FrameContext fc;
    fc = fc.next(0.5);
    rt::animate_terrain(scene, fc);
    req.frame = 2;
    req.time = fc.time;
    auto s2 = ex.extract(scene, req);
    ASSERT_TRUE(s2.ok());
    EXPECT_TRUE(s2->terrains[0].changed);
    auto f2 = (*gpu)->render(*s2, request());
    ASSERT_TRUE(f2.ok()) << f2.error().message;
    EXPECT_TRUE(ran(*f2, "heightfield-visibility"));
    EXPECT_NE(f2->images.at("terrain.gi").rgba, f0->images.at("terrain.gi").rgba);
}

TEST_F(GpuTest, ScenesWithoutTerrainHaveNoHeightfieldPass) {
    auto scene = rt::make_builtin_scene("cornell");
    ASSERT_TRUE(scene.ok());
    test::RenderSetup setup;
    setup.width = setup.height = 32;
    auto snap = test::snapshot_of(*scene, setup);
    ASSERT_TRUE(snap.ok());
    EXPECT_TRUE(snap->terrains.empty());
    auto gpu = render::GpuRenderer::create(ctx());
    ASSERT_TRUE(gpu.ok());
    auto plan = (*gpu)->plan(*snap);
    ASSERT_TRUE(plan.ok()) << plan.error().message;
    EXPECT_EQ(plan->find("heightfield"), std::string::npos);
    EXPECT_EQ(plan->find("terrain"), std::string::npos);
}

}  // namespace
