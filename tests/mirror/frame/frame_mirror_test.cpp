// GPU frame graph vs CPU mirror on the same snapshot: G-buffer and direct light (DESIGN.md §2, issue S5).
#include <gtest/gtest.h>

#include "runtime/scene/builtin_scenes.h"
#include "tests/support/gpu_test.h"
#include "tests/support/render_test.h"

namespace {

using test::GpuTest;

struct Both {
    render::FrameOutputs gpu, cpu;
};

Both render_both(render::vk::Context& ctx, const std::string& scene_name, int w, int h) {
    auto scene = rt::make_builtin_scene(scene_name);
    EXPECT_TRUE(scene.ok()) << scene.error().message;
    test::RenderSetup setup;
    setup.width = w;
    setup.height = h;
    auto snap = test::snapshot_of(*scene, setup);
    EXPECT_TRUE(snap.ok()) << snap.error().message;
    render::FrameRequest req;
    req.exports = {"gbuffer.ids", "gbuffer.position", "gbuffer.normal", "gbuffer.albedo", "direct"};
    auto gpu = render::GpuRenderer::create(ctx);
    EXPECT_TRUE(gpu.ok());
    auto g = (*gpu)->render(*snap, req);
    EXPECT_TRUE(g.ok()) << g.error().message;
    render::cpu::CpuRenderer cpu;
    auto c = cpu.render(*snap, req);
    EXPECT_TRUE(c.ok()) << c.error().message;
    return {std::move(*g), std::move(*c)};
}

void expect_mirror(const Both& b, double max_relmse) {
    const auto mask = test::interior_mask(b.gpu.images.at("gbuffer.ids"), b.cpu.images.at("gbuffer.ids"));
    size_t kept = 0;
    for (uint8_t m : mask) kept += m;
    const size_t geometry = test::geometry_pixels(b.cpu.images.at("gbuffer.ids"));
    // Silhouettes are a thin band: most pixels are compared.
    EXPECT_GT(double(kept), 0.8 * double(geometry)) << kept << " of " << geometry << " geometry pixels compared";
    for (const char* stage : {"gbuffer.position", "gbuffer.normal", "gbuffer.albedo", "direct"}) {
        const double e = test::masked_relmse(b.gpu.images.at(stage), b.cpu.images.at(stage), mask);
        EXPECT_LE(e, max_relmse) << stage;
        std::printf("%-18s relmse %.3g\n", stage, e);
    }
    const double e = test::masked_relmse(b.gpu.final, b.cpu.final, mask);
    EXPECT_LE(e, max_relmse) << "final";
    std::printf("%-18s relmse %.3g\n", "final", e);
}

TEST_F(GpuTest, CornellDirectLightGpuMatchesCpu) { expect_mirror(render_both(ctx(), "cornell", 96, 96), 1e-4); }

TEST_F(GpuTest, SphereOnPlaneDirectLightGpuMatchesCpu) {
    expect_mirror(render_both(ctx(), "sphere-on-plane", 96, 72), 1e-4);
}

// debug.nonfinite scans every stage output of a full GI frame (VPLs, LGH, splat, shadows, denoise) after it ran.
TEST_F(GpuTest, FullGiFrameHasNoNonFiniteStageOutput) {
    auto scene = rt::make_builtin_scene("cornell");
    ASSERT_TRUE(scene.ok());
    test::RenderSetup setup;
    setup.width = setup.height = 32;
    ASSERT_TRUE(setup.settings.set("gi", "lgh").ok());
    ASSERT_TRUE(setup.settings.set("vpl.count", "3000").ok());
    ASSERT_TRUE(setup.settings.set("debug.nonfinite", "on").ok());
    auto snap = test::snapshot_of(*scene, setup);
    ASSERT_TRUE(snap.ok());
    auto gpu = render::GpuRenderer::create(ctx());
    auto f = (*gpu)->render(*snap, {});
    EXPECT_TRUE(f.ok()) << f.error().message;
}

}  // namespace
