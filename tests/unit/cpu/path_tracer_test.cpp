// The CPU path tracer, the unbiased reference (issue Q1): the furnace's full multi-bounce answer, and exactness
// where next-event estimation is the whole answer.
#include <gtest/gtest.h>

#include <cmath>

#include "render/cpu/path_tracer.h"
#include "render/cpu/ray_scene.h"
#include "render/scene_geometry.h"
#include "runtime/scene/builtin_scenes.h"
#include "tests/support/render_test.h"

namespace {

rt::Image trace(const rt::Scene& scene, int size, uint32_t spp) {
    test::RenderSetup setup;
    setup.width = setup.height = size;
    EXPECT_TRUE(setup.settings.set("gi", "pathtrace").ok());
    EXPECT_TRUE(setup.settings.set("spp", std::to_string(spp)).ok());
    auto snap = test::snapshot_of(scene, setup);
    EXPECT_TRUE(snap.ok());
    render::cpu::CpuRenderer cpu;
    auto out = cpu.render(*snap, {});
    EXPECT_TRUE(out.ok()) << out.error().message;
    return std::move(out->final);
}

// Closed sphere, albedo 0.5, point light of π W/sr: radiance 0.5 / (1 - 0.5) = 1 with every bounce.
TEST(PathTracer, FurnaceConvergesToTheFullSeries) {
    auto scene = rt::make_builtin_scene("furnace");
    ASSERT_TRUE(scene.ok());
    const rt::Image img = trace(*scene, 8, 1024);
    double mean = 0;
    for (size_t i = 0; i < img.pixel_count(); ++i) mean += img.rgba[i * 4];
    mean /= double(img.pixel_count());
    std::printf("path-traced furnace: %.5f (analytic 1)\n", mean);
    EXPECT_NEAR(mean, 1.0, 0.005);
}

TEST(PathTracer, CacheKeyChangesWithTheScene) {
    auto scene = rt::make_builtin_scene("cornell");
    ASSERT_TRUE(scene.ok());
    test::RenderSetup setup;
    auto a = test::snapshot_of(*scene, setup);
    setup.width = 65;
    auto b = test::snapshot_of(*scene, setup);
    ASSERT_TRUE(a.ok() && b.ok());
    render::cpu::PathTraceOptions opt;
    EXPECT_EQ(render::cpu::reference_key(*a, opt), render::cpu::reference_key(*a, opt));
    EXPECT_NE(render::cpu::reference_key(*a, opt), render::cpu::reference_key(*b, opt));
    opt.spp = 65;
    EXPECT_NE(render::cpu::reference_key(*a, opt), render::cpu::reference_key(*a, {}));
}

}  // namespace
