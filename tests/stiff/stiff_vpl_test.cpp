// Stiff cases on raw VPL sets (issue Q1): VPLs built into an LGH on the GPU, splatted by the mirror over a
// receiver plane y = 0 and compared with the brute-force VPL sum under the same G-term bound ε. Each case
// asserts finite output, energy conservation (every level's intensities sum to the VPLs' flux) and its error
// against the brute-force sum, bounded by the error of the well-behaved VPL set (a random cloud over the plane).
#include <gtest/gtest.h>

#include <memory>

#include "tests/stiff/stiff_support.h"
#include "tests/support/gpu_test.h"

namespace {

using test::GpuTest;
constexpr int k_size = 48;
constexpr float k_extent = 1.2f;
constexpr uint32_t k_cloud = 4096;

// The well-behaved set: 4096 VPLs in [-1, 1] x [0.3, 1] x [-1, 1] facing down over the plane.
std::vector<shared::Vpl> cloud() {
    return stiff::vpl_cloud(k_cloud, {-1.0f, 0.3f, -1.0f}, {1.0f, 1.0f, 1.0f}, glm::vec3(1.0f, 0.8f, 0.6f), 7u);
}

const stiff::VplSplat& cloud_yardstick(render::vk::Context& ctx) {
    static std::unique_ptr<stiff::VplSplat> cached;
    if (!cached)
        cached = std::make_unique<stiff::VplSplat>(
            stiff::splat_vpls(ctx, cloud(), stiff::receiver_plane(k_size, k_extent), {}));
    return *cached;
}

void expect_sane(const stiff::VplSplat& s, double energy_tolerance) {
    EXPECT_TRUE(stiff::all_finite(s.lgh)) << rt::count_non_finite(s.lgh) << " non-finite values";
    EXPECT_TRUE(stiff::all_finite(s.reference));
    EXPECT_GT(s.header.lights, 0u);
    EXPECT_LE(s.max_level_energy_error, energy_tolerance) << "a level lost or gained energy";
    EXPECT_GT(stiff::image_sum(s.lgh), 0.0);
}

// VPLs lying on the receiving surface (y = 0, exactly on receivers, and 1e-6 above them, facing down) next to
// the cloud: d -> 0, where only the ε bound keeps the G term finite.
TEST_F(GpuTest, StiffVplOnTheReceivingSurface) {
    const stiff::VplSplat& yard = cloud_yardstick(ctx());
    std::vector<shared::Vpl> vpls = cloud();
    const glm::vec3 flux = vpls[0].flux;
    const render::cpu::GBufferImages g = stiff::receiver_plane(k_size, k_extent);
    for (int i = 0; i < 16; ++i) {
        const int px = 5 + (i % 4) * 11, py = 5 + (i / 4) * 11;
        const float* p = g.position.pixel(px, py);
        const float lift = i % 2 ? 1e-6f : 0.0f;   // on the receiver itself, or a micron above it
        vpls.push_back(stiff::make_vpl({p[0], p[1] + lift, p[2]}, {0.0f, -1.0f, 0.0f}, flux, k_cloud + i));
    }
    const stiff::VplSplat s = stiff::splat_vpls(ctx(), vpls, g, {});
    expect_sane(s, 1e-4);
    // Bound: 2x the cloud's error. The 16 VPLs carry 0.4 % of the flux and their peaks are bounded by ε.
    const double bound = 2.0 * yard.relmse;
    stiff::report("vpl-on-receiving-surface", s.relmse, yard.relmse, "random VPL cloud", bound);
    EXPECT_LE(s.relmse, bound);
}

// One VPL: every level's lights sit at the VPL with weights that sum to its flux, and the blend weights sum to 1
// over the levels, so the LGH equals the VPL up to float rounding.
TEST_F(GpuTest, StiffSingleVpl) {
    const stiff::VplSplat& yard = cloud_yardstick(ctx());
    const std::vector<shared::Vpl> vpls = {stiff::make_vpl({0.1f, 0.5f, -0.2f}, {0.0f, -1.0f, 0.0f}, {1, 1, 1})};
    const stiff::VplSplat s = stiff::splat_vpls(ctx(), vpls, stiff::receiver_plane(k_size, k_extent), {});
    expect_sane(s, 1e-5);
    // Bound: 1e-8, far below the cloud's error: the LGH of one VPL is exact (partition of unity of B).
    const double bound = 1e-8;
    stiff::report("single-vpl", s.relmse, yard.relmse, "random VPL cloud", bound);
    EXPECT_LE(s.relmse, bound);
}

// A million VPLs at one point (beyond llvmpipe's loop cap in one cell: the build chunks it): the same light as
// one VPL carrying their total flux.
TEST_F(GpuTest, StiffMillionVplsAtOnePoint) {
    const stiff::VplSplat& yard = cloud_yardstick(ctx());
    const uint32_t n = 1000000;
    const glm::vec3 p(0.1f, 0.5f, -0.2f), nrm(0.0f, -1.0f, 0.0f);
    std::vector<shared::Vpl> vpls(n, stiff::make_vpl(p, nrm, glm::vec3(1e-6f)));
    for (uint32_t i = 0; i < n; ++i) vpls[i].slot = i;
    stiff::VplSplatOptions o;
    o.reference_vpls = {stiff::make_vpl(p, nrm, glm::vec3(double(n) * double(1e-6f)))};
    const stiff::VplSplat s = stiff::splat_vpls(ctx(), vpls, stiff::receiver_plane(k_size, k_extent), o);
    EXPECT_GT(s.header.heavy_vertices, 0u) << "the single cell must be gathered in chunks";
    // Energy: float sums of 1M terms in chunks of 1024 lose < 1e-4 relative.
    expect_sane(s, 1e-4);
    // Bound: 1e-6 (a relative error of 1e-3), far below the cloud's error: exact but for float sums.
    const double bound = 1e-6;
    stiff::report("million-vpls-at-one-point", s.relmse, yard.relmse, "random VPL cloud", bound);
    EXPECT_LE(s.relmse, bound);
}

// Every VPL on one plane (y = 0.6, a lit ceiling facing down): a grid with zero extent along y.
TEST_F(GpuTest, StiffAllVplsOnOnePlane) {
    const stiff::VplSplat& yard = cloud_yardstick(ctx());
    std::vector<shared::Vpl> vpls = stiff::vpl_cloud(k_cloud, {-1.0f, 0.6f, -1.0f}, {1.0f, 0.6f, 1.0f},
                                                     glm::vec3(1.0f, 0.8f, 0.6f), 11u);
    for (shared::Vpl& v : vpls) v.normal = {0.0f, -1.0f, 0.0f};
    const stiff::VplSplat s = stiff::splat_vpls(ctx(), vpls, stiff::receiver_plane(k_size, k_extent), {});
    expect_sane(s, 1e-4);
    EXPECT_EQ(s.header.bounds_lo.y, s.header.bounds_hi.y);
    // Bound: 2x the cloud's error (a planar set is smoother along the plane, no worse across it).
    const double bound = 2.0 * yard.relmse;
    stiff::report("all-vpls-on-one-plane", s.relmse, yard.relmse, "random VPL cloud", bound);
    EXPECT_LE(s.relmse, bound);
}

// VPLs exactly on grid vertices (H forced to 1 by the minimum root size, a lattice of spacing h_1 = 1/16 centred
// on the root cell, all exactly representable), over receivers on the bottom grid plane: trilinear weights of
// exactly 0 and 1 and cell indices on their clamping edge.
TEST_F(GpuTest, StiffLightExactlyOnAGridPlane) {
    auto lattice = [](glm::vec3 offset) {
        std::vector<shared::Vpl> v;
        for (int i = -4; i <= 4; ++i)
            for (int j = -4; j <= 4; ++j)
                for (int k = -4; k <= 4; ++k)
                    v.push_back(stiff::make_vpl(glm::vec3(i / 16.0f, 0.5f + j / 16.0f, k / 16.0f) + offset,
                                                {0.0f, -1.0f, 0.0f}, glm::vec3(1.0f / 729.0f), uint32_t(v.size())));
        return v;
    };
    stiff::VplSplatOptions o;
    o.min_root_size = 1.0f;
    const auto g = stiff::receiver_plane(k_size, 1.0f);
    const stiff::VplSplat on = stiff::splat_vpls(ctx(), lattice(glm::vec3(0.0f)), g, o);
    // The well-behaved twin: the same lattice moved off the grid planes by a generic offset.
    const stiff::VplSplat off = stiff::splat_vpls(ctx(), lattice(glm::vec3(0.0123f, 0.0371f, 0.0279f)), g, o);
    ASSERT_EQ(on.header.root_size, 1.0f);
    ASSERT_EQ(on.header.origin.y, 0.0f) << "the receivers lie on the bottom grid plane";
    ASSERT_EQ(on.header.level[0].spacing, 1.0f / 16.0f);
    expect_sane(on, 1e-5);
    expect_sane(off, 1e-5);
    // Bound: 2x the off-grid lattice's error (a VPL on a vertex is the best case of the trilinear split).
    const double bound = 2.0 * off.relmse;
    stiff::report("light-on-a-grid-plane", on.relmse, off.relmse, "same lattice off the grid", bound);
    EXPECT_LE(on.relmse, bound);
}

}  // namespace
