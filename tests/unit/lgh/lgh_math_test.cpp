// The shared LGH math (shaders/shared/lgh.h, lgh_fixed.h) on the CPU: level counts, grid layout and indexing,
// trilinear contributions, the blending functions' partition of unity, the fixed-point exponents.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "render/lgh/params.h"
#include "shared/lgh.h"
#include "shared/lgh_fixed.h"

namespace {

TEST(LghMath, LevelCountFollowsTheReferenceDemo) {
    // The smallest i in [2, 11] with (2^(i-1))^3 > 10 N, L = i - 1 (notes/lgh.md §2), at most 10.
    EXPECT_EQ(shared::lgh_level_count(0), 1u);
    EXPECT_EQ(shared::lgh_level_count(1), 2u);
    EXPECT_EQ(shared::lgh_level_count(1000), 5u);
    EXPECT_EQ(shared::lgh_level_count(10000), 6u);
    EXPECT_EQ(shared::lgh_level_count(100000), 7u);
    EXPECT_EQ(shared::lgh_level_count(1000000), 8u);
    EXPECT_EQ(shared::lgh_level_count(10000000), 9u);
    EXPECT_EQ(shared::lgh_level_count(4000000000u), 10u);
    for (uint32_t n = 1; n < 20000000; n = n * 3 + 1) {
        const uint32_t L = shared::lgh_level_count(n);
        const double cells = std::pow(8.0, double(L));   // (2^(i-1))^3 with i = L + 1
        if (L < 10) {
            EXPECT_GT(cells, 10.0 * n) << n;
        }
        if (L > 1) {
            EXPECT_LE(std::pow(8.0, double(L - 1)), 10.0 * n) << n;
        }
    }
}

TEST(LghMath, HeaderGridIsACubeAroundTheBoundsWithTheTopLevelOneCell) {
    const glm::vec3 lo(-1.0f, 2.0f, 0.5f), hi(3.0f, 2.5f, 1.0f);
    const shared::LghHeader h = shared::lgh_init_header(lo, hi, 1000, 1000, 2.0f, 10, 1e-3f, 0);
    EXPECT_EQ(h.levels, 5u);
    EXPECT_FLOAT_EQ(h.root_size, 1.1f * 4.0f);
    for (int a = 0; a < 3; ++a) {
        EXPECT_LT(h.origin[a], lo[a]);
        EXPECT_GT(h.origin[a] + h.root_size, hi[a]);
        EXPECT_NEAR(h.origin[a] + 0.5f * h.root_size, 0.5f * (lo[a] + hi[a]), 1e-6f);
    }
    for (uint32_t l = 1; l <= h.levels; ++l) {
        EXPECT_EQ(h.level[l - 1].res, (1u << (h.levels - l)) + 1);
        EXPECT_FLOAT_EQ(h.level[l - 1].spacing, h.root_size / float(1u << (h.levels - l)));
    }
    EXPECT_EQ(h.level[h.levels - 1].res, 2u);                     // the top level is one cell
    EXPECT_FLOAT_EQ(h.level[h.levels - 1].spacing, h.root_size);
    EXPECT_FLOAT_EQ(h.inv_h1 * h.level[0].spacing, 1.0f);
    // Bitmap layout: levels one after the other, after the cells.
    EXPECT_EQ(h.level[0].word_offset, h.cell_words);
    for (uint32_t l = 2; l <= h.levels; ++l)
        EXPECT_EQ(h.level[l - 1].word_offset, h.level[l - 2].word_offset + shared::lgh_level_words(h.level[l - 2].res));
    EXPECT_EQ(h.total_words, h.level[h.levels].word_offset);
    const render::lgh::BitmapLayout b = render::lgh::bitmap_layout(h.levels);
    EXPECT_EQ(b.cell_words, h.cell_words);
    EXPECT_EQ(b.total_words, h.total_words);
}

TEST(LghMath, RootSizeNeverFallsBelowTheMinimum) {
    const glm::vec3 p(5.0f, -3.0f, 2.0f);
    const shared::LghHeader one = shared::lgh_init_header(p, p, 1, 1, 1.0f, 10, 0.25f, 0);
    EXPECT_EQ(one.root_size, 0.25f);
    EXPECT_EQ(one.levels, 2u);
    const shared::LghHeader none = shared::lgh_init_header(glm::vec3(3e38f), glm::vec3(-3e38f), 0, 0, 0.0f, 10, 0.0f, 0);
    EXPECT_EQ(none.levels, 1u);
    EXPECT_GT(none.root_size, 0.0f);
    EXPECT_TRUE(std::isfinite(none.inv_h1));
    // Zero extent on one axis only: H from the others.
    const shared::LghHeader plane = shared::lgh_init_header({0, 0, 1}, {2, 4, 1}, 100, 100, 1.0f, 10, 1e-3f, 0);
    EXPECT_FLOAT_EQ(plane.root_size, 4.4f);
    // The storage's level bound caps L.
    EXPECT_EQ(shared::lgh_init_header({0, 0, 0}, {1, 1, 1}, 1000000, 1000000, 1.0f, 6, 1e-3f, 0).levels, 6u);
}

TEST(LghMath, CellKeysAndVertexKeysRoundTrip) {
    for (uint32_t levels : {1u, 2u, 3u, 5u, 8u, 10u}) {
        const uint32_t res = shared::lgh_level_res(levels, 1), cells = res - 1;
        std::mt19937 rng(levels);
        std::set<uint32_t> keys;
        for (int i = 0; i < 2000; ++i) {
            const glm::uvec3 c(rng() % cells, rng() % cells, rng() % cells);
            const uint32_t k = shared::lgh_cell_key(c, res);
            EXPECT_LT(k, cells * cells * cells);
            EXPECT_EQ(shared::lgh_cell_from_key(k, res), c);
            const uint32_t parity = (c.x & 1u) | ((c.y & 1u) << 1) | ((c.z & 1u) << 2);
            EXPECT_EQ(shared::lgh_key_class(k, res), cells >= 2 ? parity : 0u);
            const glm::uvec3 v(rng() % res, rng() % res, rng() % res);
            EXPECT_EQ(shared::lgh_unpack_vertex(shared::lgh_pack_vertex(v)), v);
        }
    }
    // Bitmap order is lexicographic (z, y, x): the storage order of every level.
    const uint32_t res = 33, rw = shared::lgh_row_words(res);
    EXPECT_LT(shared::lgh_bit_index({32, 0, 0}, res, rw), shared::lgh_bit_index({0, 1, 0}, res, rw));
    EXPECT_LT(shared::lgh_bit_index({32, 32, 0}, res, rw), shared::lgh_bit_index({0, 0, 1}, res, rw));
}

TEST(LghMath, TwoCellsOfOneParityClassShareNoVertex) {
    const uint32_t res = 9, cells = res - 1;
    for (uint32_t p = 0; p < 8; ++p) {
        std::set<uint32_t> seen;
        for (uint32_t z = 0; z < cells; ++z)
            for (uint32_t y = 0; y < cells; ++y)
                for (uint32_t x = 0; x < cells; ++x) {
                    const glm::uvec3 c(x, y, z);
                    if (shared::lgh_key_class(shared::lgh_cell_key(c, res), res) != p) continue;
                    for (uint32_t o = 0; o < 8; ++o) {
                        const glm::uvec3 v = c + glm::uvec3(o & 1u, (o >> 1) & 1u, o >> 2);
                        EXPECT_TRUE(seen.insert(shared::lgh_pack_vertex(v)).second) << "class " << p;
                    }
                }
    }
}

TEST(LghMath, CornerWeightsOfAVplSumToOne) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (int i = 0; i < 100000; ++i) {
        const glm::vec3 f(u(rng), u(rng), u(rng));
        double sum = 0.0;
        for (uint32_t o = 0; o < 8; ++o) sum += shared::lgh_corner_weight(f, {o & 1u, (o >> 1) & 1u, o >> 2});
        ASSERT_NEAR(sum, 1.0, 1e-6) << f.x << " " << f.y << " " << f.z;
    }
    // Corners exactly on the VPL: weight 1 there, 0 elsewhere.
    EXPECT_EQ(shared::lgh_corner_weight({0, 0, 0}, {0, 0, 0}), 1.0f);
    EXPECT_EQ(shared::lgh_corner_weight({0, 0, 0}, {1, 0, 0}), 0.0f);
}

TEST(LghMath, LocateKeepsPositionsInsideTheGrid) {
    const glm::vec3 origin(-1.0f);
    const float inv_h = 4.0f;   // h = 0.25, res 9 -> 8 cells
    glm::vec3 f;
    EXPECT_EQ(shared::lgh_locate({-1.0f, -1.0f, -1.0f}, origin, inv_h, 9, f), glm::uvec3(0));
    EXPECT_EQ(f, glm::vec3(0.0f));
    EXPECT_EQ(shared::lgh_locate({1.0f, 1.0f, 1.0f}, origin, inv_h, 9, f), glm::uvec3(7));   // the far corner
    EXPECT_EQ(f, glm::vec3(1.0f));
    EXPECT_EQ(shared::lgh_locate({0.1f, -0.9f, 0.6f}, origin, inv_h, 9, f), glm::uvec3(4, 0, 6));
    EXPECT_NEAR(f.x, 0.4f, 1e-5f);
}

// The blending functions sum to 1 over the drawn levels at every distance, for every alpha of the settings
// range, every level count and both finest drawn levels; each lies in [0, 1]; the top level reaches any distance.
TEST(LghMath, BlendingFunctionsArePartitionsOfUnity) {
    const float alphas[] = {0.25f, 0.5f, 0.75f, 1.0f, 1.5f, 2.0f, 3.0f, 4.0f, 8.0f, 16.0f};
    const float h1 = 0.37f;
    double worst = 0.0;
    for (float alpha : alphas)
        for (uint32_t top = 1; top <= shared::k_lgh_max_levels; ++top)
            for (uint32_t min_level = 0; min_level <= std::min(top, 1u); ++min_level) {
                const float rmax = shared::lgh_radius(alpha, h1, top);
                const int steps = 20000;
                for (int s = 0; s <= steps + 8; ++s) {
                    // A dense sweep of [0, 4 r_top], then the breakpoints r/2, r, 2r of every level exactly.
                    float d = s <= steps ? 4.0f * rmax * float(s) / float(steps) : 0.0f;
                    if (s > steps) {
                        const uint32_t l = min_level + uint32_t(s - steps - 1) % (top - min_level + 1);
                        const float r = shared::lgh_radius(alpha, h1, l);
                        d = (s - steps) % 3 == 0 ? 0.5f * r : (s - steps) % 3 == 1 ? r : 2.0f * r;
                    }
                    double sum = 0.0;
                    for (uint32_t l = min_level; l <= top; ++l) {
                        const float b = shared::lgh_blend(d, l, min_level, top, shared::lgh_radius(alpha, h1, l));
                        ASSERT_GE(b, 0.0f);
                        ASSERT_LE(b, 1.0f);
                        sum += b;
                    }
                    worst = std::max(worst, std::abs(sum - 1.0));
                    ASSERT_NEAR(sum, 1.0, 1e-5) << "alpha " << alpha << " top " << top << " min " << min_level << " d " << d;
                }
                // Far outside the VPLs only the top level contributes, with weight 1.
                EXPECT_EQ(shared::lgh_blend(1e6f * rmax, top, min_level, top, rmax), 1.0f);
                EXPECT_LT(shared::lgh_support(top, top, rmax), 0.0f);
                if (top > min_level) {
                    EXPECT_EQ(shared::lgh_blend(1e6f * rmax, min_level, min_level, top, shared::lgh_radius(alpha, h1, min_level)), 0.0f);
                }
            }
    std::printf("largest |sum B - 1| over the sweeps: %.3g\n", worst);
}

TEST(LghMath, RadiiDoubleFromLevelToLevel) {
    for (uint32_t l = 0; l < 10; ++l)
        EXPECT_EQ(shared::lgh_radius(1.5f, 0.2f, l + 1), 2.0f * shared::lgh_radius(1.5f, 0.2f, l));
    EXPECT_FLOAT_EQ(shared::lgh_radius(1.0f, 0.2f, 0), 0.1f);   // h_0 = h_1 / 2
    EXPECT_FLOAT_EQ(shared::lgh_radius(2.0f, 0.2f, 3), 1.6f);   // alpha h_3
    EXPECT_EQ(shared::lgh_support(2, 5, 1.0f), 2.0f);
}

TEST(LghMath, FixedPointExponentsBoundTheSums) {
    for (uint32_t n : {1u, 7u, 1000u, 1000000u, 16000000u})
        for (float fmax : {1e-12f, 1e-3f, 1.0f, 3.5f, 1e6f, 1e12f}) {
            const int e = shared::lgh_flux_exponent(fmax, n);
            // n contributions of at most fmax stay below 2^60 (re-centring multiplies by at most 4).
            EXPECT_LT(std::ldexp(double(fmax) * n, e), std::ldexp(1.0, 61)) << n << " " << fmax;
            EXPECT_GE(std::ldexp(double(fmax) * n, e), std::ldexp(1.0, 58)) << n << " " << fmax;
            EXPECT_LE(std::ldexp(double(n), shared::lgh_weight_exponent(n)), std::ldexp(1.0, 60));
        }
    // Quantisation is truncation of value x 2^e, exact for representable values.
    EXPECT_EQ(shared::lgh_q(1.5f, 4), 24);
    EXPECT_EQ(shared::lgh_q(-1.75f, 2), -7);
    EXPECT_EQ(shared::lgh_dq(24, 4), 1.5f);
}

}  // namespace
