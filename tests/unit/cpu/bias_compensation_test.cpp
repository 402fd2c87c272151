// Bias compensation of the G-term bound (issue Q1, render/cpu/bias_compensation.h). The bounded VPL sum plus the
// gathered residual has the expectation of the unbounded VPL sum, which is what the path tracer computes when it
// stops after as many bounces as the VPLs carry (cornell: 3 VPL bounces = path depth 4). So the test compares
// energies against that path tracer where the bound takes the most: pixels where the compensation's own measure
// of the removed G-term share is high (the box's corners), and over the whole image.
#include <gtest/gtest.h>

#include <cmath>

#include "render/cpu/bias_compensation.h"
#include "render/cpu/cpu_renderer.h"
#include "runtime/scene/builtin_scenes.h"
#include "tests/support/render_test.h"

namespace {

constexpr int k_size = 32;

render::FrameOutputs render_cornell(const std::vector<std::pair<std::string, std::string>>& set,
                                    std::vector<std::string> exports = {}) {
    auto scene = rt::make_builtin_scene("cornell");
    EXPECT_TRUE(scene.ok());
    test::RenderSetup setup;
    setup.width = setup.height = k_size;
    for (const auto& [k, v] : set) EXPECT_TRUE(setup.settings.set(k, v).ok()) << k;
    auto snap = test::snapshot_of(*scene, setup);
    EXPECT_TRUE(snap.ok());
    render::cpu::CpuRenderer cpu;
    render::FrameRequest req;
    req.exports = std::move(exports);
    auto out = cpu.render(*snap, req);
    EXPECT_TRUE(out.ok()) << out.error().message;
    return std::move(*out);
}

// Sum of the three channels over the pixels where mask != 0 (every pixel for an empty mask).
double energy(const rt::Image& img, const std::vector<uint8_t>& mask = {}) {
    double s = 0;
    for (size_t i = 0; i < img.pixel_count(); ++i)
        if (mask.empty() || mask[i]) s += double(img.rgba[i * 4]) + img.rgba[i * 4 + 1] + img.rgba[i * 4 + 2];
    return s;
}

TEST(BiasCompensation, NoBoundNoCompensation) {
    const render::FrameOutputs o = render_cornell(
        {{"gi", "ir"}, {"vpl.count", "600"}, {"lgh.epsilon", "0"}, {"ir.bias_compensation", "on"}}, {"compensation"});
    ASSERT_TRUE(o.images.count("compensation"));
    EXPECT_EQ(energy(o.images.at("compensation")), 0.0);
    EXPECT_EQ(o.counters.at("compensation.gathers"), 0.0);   // every gather step stops at a removed share of 0
}

TEST(BiasCompensation, RestoresTheEnergyTheBoundRemoves) {
    // The path tracer limited to the VPLs' bounces, with more samples than the VPL estimates need.
    const render::FrameOutputs pt =
        render_cornell({{"gi", "pathtrace"}, {"spp", "2048"}, {"pt.max_depth", "4"}, {"seed", "7"}});
    for (const char* eps : {"0.1", "0.03"}) {
        SCOPED_TRACE(std::string("lgh.epsilon ") + eps);
        const std::vector<std::pair<std::string, std::string>> ir = {
            {"gi", "ir"}, {"vpl.count", "8000"}, {"lgh.epsilon", eps}, {"seed", "3"}};
        auto with = ir;
        with.push_back({"ir.bias_compensation", "on"});
        with.push_back({"ir.compensation_spp", "64"});
        const render::FrameOutputs bounded = render_cornell(ir);
        const render::FrameOutputs comp = render_cornell(with, {"compensation", "compensation.removed"});
        const rt::Image& removed = comp.images.at("compensation.removed");
        // Corners: pixels where the bound takes at least 2 % of the hemisphere's G-term.
        std::vector<uint8_t> corner(removed.pixel_count(), 0);
        size_t corners = 0;
        for (size_t i = 0; i < corner.size(); ++i) corners += corner[i] = removed.rgba[i * 4] >= 0.02f ? 1 : 0;
        const double ref_all = energy(pt.final), ref_corner = energy(pt.final, corner);
        const double b_all = energy(bounded.final) / ref_all, b_corner = energy(bounded.final, corner) / ref_corner;
        const double c_all = energy(comp.final) / ref_all, c_corner = energy(comp.final, corner) / ref_corner;
        std::printf("eps %s: %zu corner pixels; energy / path tracer (depth 4): bounded %.4f (corners %.4f), "
                    "compensated %.4f (corners %.4f); %.0f gathers\n",
                    eps, corners, b_all, b_corner, c_all, c_corner, comp.counters.at("compensation.gathers"));
        ASSERT_GE(corners, size_t(100));
        // The bound takes 5-7 % of the corners' light here (seeds 3-5: 0.935-0.948 at both ε).
        EXPECT_LT(b_corner, 0.965);
        // Compensated, the corners are back to the path tracer within the VPL set's own scatter: over seeds 3-5
        // the corners' ratio is 0.980-0.993 at 8000 VPLs and 64 gather directions (0.990-1.000 at 32000 and 256),
        // the whole image's 0.996-0.997 (the unbounded sum of the same VPLs: 0.9958).
        EXPECT_NEAR(c_corner, 1.0, 0.03);
        EXPECT_GT(c_corner - b_corner, 0.03);
        EXPECT_NEAR(c_all, 1.0, 0.01);
        // Adding the residual never takes light away: the bounded frame is the compensated one minus it.
        const rt::Image& r = comp.images.at("compensation");
        for (float v : r.rgba) ASSERT_TRUE(std::isfinite(v) && v >= 0.0f);
    }
}

}  // namespace
