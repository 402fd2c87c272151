// The shadow-sample race (shaders/shared/lgh_shadow.h, issue L4): winners drawn in proportion to the candidates'
// weights, and Û = F Σf / f an unbiased estimate of the unshadowed sum ΣF. Fixed candidates (no jitter), the
// frame seed varied.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "shared/lgh_shadow.h"
#include "tests/stats/chi_square.h"

namespace {

struct Candidates {
    shared::SplatParams sp{};
    std::vector<shared::GridLight> lights;
    glm::vec3 x{0.0f}, n{0.0f, 1.0f, 0.0f}, albedo{0.7f};
};

// Eight lights above a receiver at different distances and intensities: very unequal weights.
Candidates make_candidates() {
    Candidates c;
    c.sp.alpha = 1.0f;
    c.sp.h1 = 0.25f;
    c.sp.eps2 = 1e-4f;
    c.sp.min_level = 1;
    c.sp.top_level = 3;   // level 3 reaches every receiver
    for (int i = 0; i < 8; ++i) {
        shared::GridLight g{};
        g.centre = glm::vec3(0.3f * float(i) - 1.0f, 1.0f + 0.2f * float(i), 0.1f * float(i));
        g.level = 3;
        g.intensity = glm::vec3(1.0f + float(i * i), 2.0f, 0.5f + float(i));
        g.normal = glm::vec3(0.0f, -1.0f, 0.0f);
        g.normal_abs = glm::vec3(0.0f, 1.0f, 0.0f);
        g.spread = glm::vec3(0.1f);
        g.weight = 1.0f;
        c.lights.push_back(g);
    }
    return c;
}

struct Race {
    uint32_t winner = ~0u;
    float sum = 0.0f;
    shared::ShadowCandidate best{};
};

Race race(const Candidates& c, const shared::ShadowParams& shp, uint32_t pixel, uint32_t m) {
    Race r;
    uint64_t best = ~uint64_t(0);
    for (uint32_t id = 0; id < c.lights.size(); ++id) {
        const shared::GridLight& g = c.lights[id];
        const shared::ShadowCandidate cand =
            shared::shadow_candidate(c.sp, shp, pixel, m, id, g, g.intensity, c.x, c.n, c.albedo);
        if (!(cand.weight > 0.0f)) continue;
        r.sum += cand.weight;
        const uint64_t key = (uint64_t(shared::shadow_key_bits(cand)) << 32) | id;
        if (key < best) {
            best = key;
            r.winner = id;
            r.best = cand;
        }
    }
    return r;
}

TEST(ShadowSelection, WinnersAreDrawnInProportionToTheirWeights) {
    const Candidates c = make_candidates();
    shared::ShadowParams shp{1, 1, 0.0f, 0};   // no jitter: each light's weight is fixed
    std::vector<double> weight(c.lights.size(), 0.0), count(c.lights.size(), 0.0);
    double total = 0;
    const int draws = 40000;
    for (int s = 0; s < draws; ++s) {
        shp.frame_seed = shared::shadow_frame_seed(7u, uint32_t(s));
        const Race r = race(c, shp, 12345u, 0u);
        ASSERT_LT(r.winner, c.lights.size());
        count[r.winner] += 1.0;
        if (s == 0) {
            for (uint32_t id = 0; id < c.lights.size(); ++id) {
                const shared::GridLight& g = c.lights[id];
                weight[id] = shared::shadow_candidate(c.sp, shp, 0, 0, id, g, g.intensity, c.x, c.n, c.albedo).weight;
                total += weight[id];
            }
        }
    }
    std::vector<double> expected;
    for (double w : weight) expected.push_back(draws * w / total);
    const test::ChiSquare chi = test::chi_square(count, expected);
    const double critical = test::chi_square_critical(chi.dof, 1e-3);
    std::printf("chi2 %.2f (dof %d, critical %.2f at 1e-3)\n", chi.statistic, chi.dof, critical);
    EXPECT_LT(chi.statistic, critical);
}

// E[Û] = Σ_i F_i, with jitter (the candidates' positions and weights change per draw, and so does ΣF).
TEST(ShadowSelection, UnshadowedEstimateIsUnbiased) {
    const Candidates c = make_candidates();
    shared::ShadowParams shp{4, 1, 0.5f, 0};
    double sum_u = 0, sum_u2 = 0, sum_f = 0;
    const int draws = 20000;
    for (int s = 0; s < draws; ++s) {
        shp.frame_seed = shared::shadow_frame_seed(3u, uint32_t(s));
        const uint32_t m = uint32_t(s) % 4u;
        const Race r = race(c, shp, 777u, m);
        const double u = shared::shadow_unshadowed_estimate(r.best, r.sum).y;
        sum_u += u;
        sum_u2 += u * u;
        // The exact ΣF of this draw's candidates.
        double f = 0;
        for (uint32_t id = 0; id < c.lights.size(); ++id) {
            const shared::GridLight& g = c.lights[id];
            f += shared::shadow_candidate(c.sp, shp, 777u, m, id, g, g.intensity, c.x, c.n, c.albedo).radiance.y;
        }
        sum_f += f;
    }
    const double mean_u = sum_u / draws, mean_f = sum_f / draws;
    const double se = std::sqrt(std::max(sum_u2 / draws - mean_u * mean_u, 0.0) / draws);
    std::printf("E[U] %.6f, E[sum F] %.6f, standard error %.2g\n", mean_u, mean_f, se);
    EXPECT_NEAR(mean_u, mean_f, 4.0 * se + 1e-6 * mean_f);
}

// Levels below shadow.min_level and lights whose blend weight is 0 take no part.
TEST(ShadowSelection, LevelsBelowTheMinimumAndLightsOutOfReachTakeNoPart) {
    Candidates c = make_candidates();
    shared::ShadowParams shp{1, 4, 0.5f, 9};
    for (const shared::GridLight& g : c.lights)
        EXPECT_EQ(shared::shadow_candidate(c.sp, shp, 1, 0, 0, g, g.intensity, c.x, c.n, c.albedo).weight, 0.0f);
    shp.min_level = 1;
    shared::GridLight far = c.lights[0];
    far.level = 1;   // support 2 r_1 = 0.5 < its distance
    EXPECT_EQ(shared::shadow_candidate(c.sp, shp, 1, 0, 0, far, far.intensity, c.x, c.n, c.albedo).weight, 0.0f);
}

}  // namespace
