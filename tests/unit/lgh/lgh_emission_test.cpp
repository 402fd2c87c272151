// The grid lights' emission lobe (shared::lgh_emission_cosine, shaders/shared/lgh_splat.h) against the mean
// clamped cosine of the VPLs a light stands for, with the light made the way the build makes it: the VPLs'
// contributions to one vertex (lgh_contribution), turned into a GridLight (lgh_make_light).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "shared/lgh.h"
#include "shared/lgh_splat.h"

namespace {

struct Vpl {
    glm::vec3 f;        // position in the cell, [0, 1)^3
    glm::vec3 flux;
    glm::vec3 normal;   // unit
};

// The grid light of corner (0,0,0) of one level-1 cell holding `vpls`, and each VPL's weight w·l in it.
shared::GridLight corner_light(const std::vector<Vpl>& vpls, std::vector<double>* weights = nullptr) {
    shared::LghSums s = shared::lgh_sums_zero();
    for (const Vpl& v : vpls) {
        const shared::LghSums c =
            shared::lgh_contribution(v.f, glm::uvec3(0), v.flux, shared::luminance(v.flux), v.normal);
        shared::lgh_sums_add(s, c);
        if (weights) weights->push_back(c.s1.w);
    }
    return shared::lgh_make_light(s, 1, glm::uvec3(0), 1.0f, glm::vec3(0.0f), 0);
}

double exact_cosine(const std::vector<Vpl>& vpls, const std::vector<double>& weights, glm::vec3 u) {
    double sum = 0, total = 0;
    for (size_t i = 0; i < vpls.size(); ++i) {
        sum += weights[i] * std::max(0.0, double(glm::dot(vpls[i].normal, u)));
        total += weights[i];
    }
    return sum / total;
}

// Evenly spread unit directions (a Fibonacci sphere): each stands for 4π / count steradians.
std::vector<glm::vec3> sphere(int count) {
    std::vector<glm::vec3> d;
    const double golden = M_PI * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < count; ++i) {
        const double z = 1.0 - 2.0 * (i + 0.5) / count, r = std::sqrt(1.0 - z * z), phi = golden * i;
        d.emplace_back(float(r * std::cos(phi)), float(r * std::sin(phi)), float(z));
    }
    return d;
}

glm::vec3 random_unit(std::mt19937& rng) {
    std::normal_distribution<float> g(0.0f, 1.0f);
    glm::vec3 v;
    do v = glm::vec3(g(rng), g(rng), g(rng));
    while (glm::dot(v, v) < 1e-6f);
    return glm::normalize(v);
}

Vpl random_vpl(std::mt19937& rng, glm::vec3 normal) {
    std::uniform_real_distribution<float> u(0.0f, 0.999f);
    return {glm::vec3(u(rng), u(rng), u(rng)), glm::vec3(0.2f + u(rng), 0.5f * u(rng), 1.0f), normal};
}

// One normal, or many equal ones, of any orientation: the lobe is the clamped cosine itself, so a raw VPL
// (normal_abs = |n|) and a coherent cell lose nothing.
TEST(LghEmission, EqualNormalsGiveTheirClampedCosine) {
    std::mt19937 rng(11);
    const std::vector<glm::vec3> dirs = sphere(2000);
    for (int t = 0; t < 50; ++t) {
        const glm::vec3 n = random_unit(rng);
        std::vector<Vpl> vpls;
        for (int i = 0; i < 1 + t % 5; ++i) vpls.push_back(random_vpl(rng, n));
        const shared::GridLight g = corner_light(vpls);
        for (const glm::vec3& u : dirs) {
            const float want = std::max(0.0f, glm::dot(n, u));
            ASSERT_NEAR(shared::lgh_emission_cosine(g.normal, g.normal_abs, u), want, 2e-6f) << t;
            ASSERT_NEAR(shared::lgh_emission_cosine(n, glm::abs(n), u), want, 1e-6f) << t;
        }
    }
}

// Axis-aligned surfaces meeting in a cell (a floor-wall corner, three walls) and the two sides of a thin wall are
// exact in every direction: nothing leaves behind the surfaces (a clamped-cosine lobe about the mean normal of
// length |n̄| is 0.25 too low at 30 degrees from the wall toward its receivers, for equal weights).
TEST(LghEmission, AxisAlignedSurfacesMeetingInACellAreExact) {
    std::mt19937 rng(5);
    const std::vector<glm::vec3> dirs = sphere(4000);
    const glm::vec3 up(0, 1, 0), side(1, 0, 0);
    std::vector<Vpl> wall;
    for (int i = 0; i < 6; ++i) wall.push_back(random_vpl(rng, i % 2 ? side : -side));
    std::vector<double> ww;
    const shared::GridLight gw = corner_light(wall, &ww);
    for (const glm::vec3& u : dirs)
        ASSERT_NEAR(shared::lgh_emission_cosine(gw.normal, gw.normal_abs, u), exact_cosine(wall, ww, u), 2e-6);

    for (const std::vector<glm::vec3>& normals : {std::vector<glm::vec3>{up, side},
                                                  std::vector<glm::vec3>{up, side, glm::vec3(0, 0, -1)},
                                                  std::vector<glm::vec3>{up, -side, side}}) {
        std::vector<Vpl> corner;
        for (int i = 0; i < 9; ++i) corner.push_back(random_vpl(rng, normals[size_t(i) % normals.size()]));
        std::vector<double> wc;
        const shared::GridLight gc = corner_light(corner, &wc);
        for (const glm::vec3& u : dirs)
            ASSERT_NEAR(shared::lgh_emission_cosine(gc.normal, gc.normal_abs, u), exact_cosine(corner, wc, u), 2e-6);
    }
}

// Any mixture of normals: the lobe lies between its bounds (max(0, n̄·u) below, ½ (n̄·u + A·|u|) above, which hold
// for the exact mean too), integrates to π over the sphere as the clamped cosines do, and stays close to the mean.
TEST(LghEmission, MixturesKeepTheirEnergy) {
    std::mt19937 rng(7);
    const std::vector<glm::vec3> dirs = sphere(6000);
    const double sr = 4.0 * M_PI / double(dirs.size());
    for (int t = 0; t < 200; ++t) {
        std::vector<Vpl> vpls;
        const int k = 1 + t % 6;
        for (int i = 0; i < k; ++i) vpls.push_back(random_vpl(rng, random_unit(rng)));
        std::vector<double> w;
        const shared::GridLight g = corner_light(vpls, &w);
        double e = 0, exact = 0, err2 = 0;
        for (const glm::vec3& u : dirs) {
            const double c = shared::lgh_emission_cosine(g.normal, g.normal_abs, u), x = exact_cosine(vpls, w, u);
            const double lower = std::max(0.0f, glm::dot(g.normal, u));
            const double upper = 0.5 * (glm::dot(g.normal, u) + glm::dot(g.normal_abs, glm::abs(u)));
            ASSERT_GE(x, lower - 2e-6) << t;
            ASSERT_LE(x, upper + 2e-6) << t;
            ASSERT_GE(c, lower - 1e-7) << t;
            ASSERT_LE(c, std::max(upper, lower) + 1e-7) << t;
            e += c * sr;
            exact += x * sr;
            err2 += (c - x) * (c - x);
        }
        EXPECT_NEAR(exact, M_PI, 2e-3) << t;
        EXPECT_NEAR(e, M_PI, 2e-3) << t;
        EXPECT_LT(std::sqrt(err2 / double(dirs.size())), 0.15) << t;
    }
}

}  // namespace
