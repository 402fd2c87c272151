// Degenerate inputs of the GPU LGH build, in float and in fixed point, each against the CPU mirror fed the same
// VPLs and grid (1e-4 relative in float, bit-identical raw sums in fixed point), with the invariants: 0 VPLs,
// 1 VPL, all VPLs at one point (beyond llvmpipe's loop cap in one cell), all on one plane (zero extent on an
// axis), zero flux, and a scene 1e5 across with 1e-3 detail.
#include <gtest/gtest.h>

#include "render/lgh/synthetic.h"
#include "tests/support/gpu_test.h"
#include "tests/unit/lgh/lgh_check.h"

namespace {

using render::lgh::Accumulation;

class LghDegenerate : public test::GpuTest, public ::testing::WithParamInterface<Accumulation> {
protected:
    lgh_test::Built run(const std::vector<shared::Vpl>& vpls, uint32_t capacity = 0, int64_t count = -1) {
        render::lgh::LghParams p;
        p.accumulation = GetParam();
        p.min_root_size = 1e-2f;
        auto g = lgh_test::build_gpu(ctx(), vpls, p, capacity, count);
        EXPECT_TRUE(g.ok()) << (g.ok() ? "" : g.error().message);
        if (!g.ok()) return {};
        const uint32_t n = count < 0 ? uint32_t(vpls.size()) : uint32_t(count);
        EXPECT_EQ(lgh_test::check_invariants(vpls, n, g->header, g->lights, g->keys), "");
        auto c = lgh_test::build_cpu(vpls, p, &g->header, n);
        EXPECT_TRUE(c.ok()) << (c.ok() ? "" : c.error().message);
        if (c.ok()) {
            EXPECT_EQ(lgh_test::compare(*g, *c, GetParam() == Accumulation::fixed64 ? 0.0 : 1e-4), "");
        }
        return std::move(*g);
    }
};

shared::Vpl vpl(glm::vec3 p, glm::vec3 flux = {0.3f, 0.2f, 0.1f}, glm::vec3 n = {0, 1, 0}) {
    shared::Vpl v{};
    v.position = p;
    v.normal = n;
    v.flux = flux;
    return v;
}

TEST_P(LghDegenerate, NoVpls) {
    const auto g = run({}, 64, 0);
    EXPECT_EQ(g.header.vpl_count, 0u);
    EXPECT_EQ(g.header.levels, 1u);
    EXPECT_EQ(g.header.cells, 0u);
    EXPECT_EQ(g.header.vertices, 0u);
    EXPECT_EQ(g.header.lights, 0u);
}

TEST_P(LghDegenerate, OneVpl) {
    const shared::Vpl v = vpl({1.5f, -2.0f, 7.25f});
    const auto g = run({v});
    EXPECT_EQ(g.header.levels, 2u);
    EXPECT_EQ(g.header.root_size, 1e-2f);
    ASSERT_GT(g.lights.size(), 0u);
    for (const auto& l : g.lights) {
        EXPECT_LT(glm::length(l.centre - v.position), 1e-5f);
        EXPECT_LE(std::max({l.spread.x, l.spread.y, l.spread.z}), 1e-3f * l.spacing);
        EXPECT_NEAR(glm::length(l.normal), 1.0f, 1e-5f);
    }
}

TEST_P(LghDegenerate, AllVplsAtOnePointBeyondTheLoopCap) {
    const std::vector<shared::Vpl> vpls(100000, vpl({-3.0f, 4.0f, 0.5f}));
    const auto g = run(vpls);
    EXPECT_EQ(g.header.cells, 1u);
    EXPECT_GE(g.header.heavy_vertices, 1u);
    for (const auto& l : g.lights) EXPECT_LT(glm::length(l.centre - vpls[0].position), 1e-5f);
}

TEST_P(LghDegenerate, AllVplsOnOnePlane) {
    auto vpls = render::lgh::synthetic_room_vpls(20000, 21);
    for (auto& v : vpls) {
        v.position.y = 3.0f;
        v.normal = {0, 1, 0};
    }
    const auto g = run(vpls);
    EXPECT_FLOAT_EQ(g.header.bounds_lo.y, g.header.bounds_hi.y);
    EXPECT_GT(g.header.lights, 0u);
    for (const auto& l : g.lights) {
        EXPECT_NEAR(l.centre.y, 3.0f, 1e-5f);
        EXPECT_LE(l.spread.y, 1e-3f * l.spacing);
    }
}

TEST_P(LghDegenerate, ZeroFluxVplsMakeNoLights) {
    auto vpls = render::lgh::synthetic_room_vpls(5000, 22);
    for (auto& v : vpls) v.flux = glm::vec3(0.0f);
    const auto g = run(vpls);
    EXPECT_EQ(g.header.valid_vpls, 5000u);
    EXPECT_GT(g.header.vertices, 0u);
    EXPECT_EQ(g.header.lights, 0u);
}

TEST_P(LghDegenerate, SceneOf1e5WithDetailOf1e3) {
    std::vector<shared::Vpl> vpls;
    for (int i = 0; i < 4000; ++i)
        vpls.push_back(vpl(glm::vec3(float(i % 16), float((i / 16) % 16), float(i / 256)) * 1e-3f, {0.01f, 0.02f, 0.03f}));
    for (int i = 0; i < 100; ++i) vpls.push_back(vpl({1e5f - float(i), 5e4f, float(i) * 1e-3f}));
    const auto g = run(vpls);
    EXPECT_GT(g.header.root_size, 1e5f);
    EXPECT_GT(g.header.lights, 0u);
}

INSTANTIATE_TEST_SUITE_P(Modes, LghDegenerate, ::testing::Values(Accumulation::float32, Accumulation::fixed64),
                         [](const auto& info) { return std::string(render::lgh::to_string(info.param)); });

}  // namespace
