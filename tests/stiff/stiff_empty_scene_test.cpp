// Stiff case "empty scene" (issue Q1): a scene without meshes renders (it once failed: the GPU scene imported
// zero-size mesh buffers on its first frame when there were no meshes to upload).
#include <gtest/gtest.h>

#include "runtime/scene/scene_build.h"
#include "tests/stiff/stiff_support.h"
#include "tests/support/gpu_test.h"

namespace {

using stiff::k_frame_size;
using stiff::k_frame_vpls;
using test::GpuTest;

// No geometry at all: a point light that emits VPLs and a camera. The frame renders, no VPL lands, every image
// is finite and the indirect light is exactly 0 (the reference is exact: no surface, no light).
TEST_F(GpuTest, StiffEmptyScene) {
    rt::Scene s;
    s.name = "empty";
    stiff::add_point(s, {0.0f, 1.0f, 0.0f}, glm::vec3(10.0f), 1000, 2);
    rt::add_camera(s, {0.0f, 1.0f, 3.0f}, {0.0f, 0.0f, 0.0f}, 1.0f, 0.05f, 100.0f);
    for (const char* gi : {"lgh", "ir"}) {
        const stiff::Frame f = stiff::render_frame(ctx(), s, k_frame_size, stiff::frame_settings(gi, k_frame_vpls));
        ASSERT_TRUE(f.out.images.count("indirect")) << gi;
        EXPECT_TRUE(stiff::all_finite(f.out.final)) << gi;
        EXPECT_TRUE(stiff::all_finite(f.image("indirect"))) << gi;
        const double err = stiff::image_max_abs(f.image("indirect"));
        // Bound: exactly 0 (no yardstick needed: the analytic answer is no light).
        stiff::report(std::string("empty-scene (") + gi + ")", err, 0.0, "analytic: 0", 0.0);
        EXPECT_EQ(err, 0.0) << gi;
    }
}

}  // namespace
