// Dynamic LGH update on the CPU (issue D1, render/cpu/lgh_update.h): after random sequences of changes (moves,
// additions, removals, flux changes; spatially coherent groups and scattered VPLs) the updated fixed-point
// hierarchy is bit-identical to a fresh build of the same VPLs on the same grid; only the touched vertices are
// gathered again; a VPL leaving the root cell, a count that calls for another level count and a flux beyond the
// exponents make it rebuild, and say why; the stiff flux range 1e-6 .. 1e6 updates exactly too.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>

#include "render/cpu/lgh_update.h"
#include "tests/unit/lgh/lgh_check.h"

namespace {

using render::cpu::CpuLgh;
using render::cpu::CpuLghUpdater;
using lgh_test::make_vpl;
using lgh_test::random_change;

// The fresh build the update must equal: the same VPLs on the updated hierarchy's grid.
CpuLgh fresh(const std::vector<shared::Vpl>& vpls, const CpuLgh& updated) {
    render::cpu::CpuLghOptions o;
    o.accumulation = render::lgh::Accumulation::fixed64;
    auto r = render::cpu::build_lgh_cpu(vpls, o, &updated.header);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
    return r.ok() ? std::move(*r) : CpuLgh{};
}

// Bit-identical: header, every level's keys and raw sums, every grid light.
void expect_identical(const CpuLgh& a, const CpuLgh& b, const std::string& when) {
    SCOPED_TRACE(when);
    EXPECT_EQ(std::memcmp(&a.header, &b.header, sizeof(a.header)), 0);
    ASSERT_EQ(a.levels.size(), b.levels.size());
    for (size_t l = 0; l < a.levels.size(); ++l) {
        ASSERT_EQ(a.levels[l].keys, b.levels[l].keys) << "level " << l + 1;
        ASSERT_EQ(a.levels[l].fixed.size(), b.levels[l].fixed.size());
        EXPECT_EQ(std::memcmp(a.levels[l].fixed.data(), b.levels[l].fixed.data(),
                              a.levels[l].fixed.size() * sizeof(shared::LghFixed)),
                  0)
            << "level " << l + 1;
    }
    ASSERT_EQ(a.lights.size(), b.lights.size());
    EXPECT_EQ(std::memcmp(a.lights.data(), b.lights.data(), a.lights.size() * sizeof(shared::GridLight)), 0);
}

TEST(LghUpdate, RandomChangesEqualAFreshBuildBitForBit) {
    for (uint32_t seed : {1u, 2u, 3u}) {
        std::mt19937 rng(seed);
        const glm::vec3 lo(-2.0f, 0.0f, -1.0f), hi(3.0f, 2.5f, 1.5f);
        const uint32_t emitters = 12;
        std::vector<shared::Vpl> vpls;
        for (uint32_t e = 0; e < emitters; ++e) {   // each emitter's VPLs around its own spot
            const glm::vec3 c = make_vpl(rng, lo, hi).position;
            for (int i = 0; i < 300; ++i) {
                shared::Vpl v = make_vpl(rng, glm::max(lo, c - 0.4f), glm::min(hi, c + 0.4f));
                v.emitter = e;
                vpls.push_back(v);
            }
        }
        // Invalid VPLs (NaN position, negative flux) in the set are ignored by both.
        vpls[5].position.x = std::nanf("");
        vpls[9].flux.y = -1.0f;
        auto up = CpuLghUpdater::build(vpls);
        ASSERT_TRUE(up.ok()) << up.error().message;
        expect_identical(up->lgh(), fresh(vpls, up->lgh()), "initial build");
        std::vector<shared::Vpl> removed, added;
        uint32_t in_place = 0, layout_kept = 0;
        for (int step = 0; step < 25; ++step) {
            random_change(rng, vpls, removed, added, lo, hi, emitters);
            auto st = up->update(removed, added, vpls);
            ASSERT_TRUE(st.ok()) << st.error().message;
            in_place += st->rebuilt ? 0 : 1;
            layout_kept += st->layout_kept ? 1 : 0;
            expect_identical(up->lgh(), fresh(vpls, up->lgh()), rt::str("seed ", seed, " step ", step));
            if (!st->rebuilt && (st->removed + st->added) > 0) {
                EXPECT_GT(st->touched[0], 0u);
                EXPECT_LT(st->touched[0], up->lgh().header.level[0].count + 8 * st->removed + 1);
            }
        }
        EXPECT_EQ(in_place, 25u) << "small changes inside the margin never rebuild";
        EXPECT_GT(layout_kept, 0u) << "dimming keeps every vertex: the arrays are written in place";
        EXPECT_LT(layout_kept, 25u) << "moves add and drop vertices";
    }
}

// Only what the change touches is gathered again: moving the VPLs of one emitter among many touches a small
// part of level 1.
TEST(LghUpdate, ACoherentChangeTouchesFewVertices) {
    std::mt19937 rng(7);
    const glm::vec3 lo(0.0f), hi(10.0f, 4.0f, 10.0f);
    std::vector<shared::Vpl> vpls;
    for (uint32_t e = 0; e < 50; ++e) {
        const glm::vec3 c = make_vpl(rng, lo + 0.5f, hi - 0.5f).position;
        for (int i = 0; i < 400; ++i) {
            shared::Vpl v = make_vpl(rng, c - 0.3f, c + 0.3f);
            v.emitter = e;
            vpls.push_back(v);
        }
    }
    auto up = CpuLghUpdater::build(vpls);
    ASSERT_TRUE(up.ok()) << up.error().message;
    std::vector<shared::Vpl> removed, added;
    for (shared::Vpl& v : vpls)
        if (v.emitter == 17) {
            removed.push_back(v);
            v.position += glm::vec3(0.05f, 0.0f, -0.03f);
            added.push_back(v);
        }
    auto st = up->update(removed, added, vpls);
    ASSERT_TRUE(st.ok()) << st.error().message;
    ASSERT_FALSE(st->rebuilt) << st->reason;
    expect_identical(up->lgh(), fresh(vpls, up->lgh()), "one emitter moved");
    const auto& h = up->lgh().header;
    EXPECT_LT(st->touched[0], h.level[0].count / 10) << "2 % of the VPLs moved";
    for (uint32_t l = 1; l < h.levels; ++l) EXPECT_LE(st->touched[l], h.level[l].count);
}

TEST(LghUpdate, RebuildsWhenTheGridCannotHoldTheChangeAndSaysWhy) {
    std::mt19937 rng(11);
    const glm::vec3 lo(0.0f), hi(1.0f);
    std::vector<shared::Vpl> vpls;
    for (int i = 0; i < 2000; ++i) vpls.push_back(make_vpl(rng, lo, hi));
    auto up = CpuLghUpdater::build(vpls, 0.25f);
    ASSERT_TRUE(up.ok()) << up.error().message;

    // Within the margin: in place.
    std::vector<shared::Vpl> removed{vpls[0]}, added{vpls[0]};
    added[0].position = glm::vec3(1.2f, 0.5f, 0.5f);   // 20 % beyond the bounds, inside the 25 % margin
    vpls[0] = added[0];
    auto st = up->update(removed, added, vpls);
    ASSERT_TRUE(st.ok()) << st.error().message;
    EXPECT_FALSE(st->rebuilt) << st->reason;
    expect_identical(up->lgh(), fresh(vpls, up->lgh()), "inside the margin");

    // Beyond the root cell: rebuilt on a new grid that holds it.
    removed = {vpls[1]};
    added = {vpls[1]};
    added[0].position = glm::vec3(4.0f, 0.5f, 0.5f);
    vpls[1] = added[0];
    st = up->update(removed, added, vpls);
    ASSERT_TRUE(st.ok()) << st.error().message;
    EXPECT_TRUE(st->rebuilt);
    EXPECT_NE(st->reason.find("outside the root cell"), std::string::npos) << st->reason;
    EXPECT_GE(up->lgh().header.origin.x + up->lgh().header.root_size, 4.0f);
    expect_identical(up->lgh(), fresh(vpls, up->lgh()), "after the rebuild");

    // A flux beyond the exponents' room (2x the largest at the build).
    removed = {vpls[2]};
    added = {vpls[2]};
    added[0].flux = glm::vec3(1e4f);
    vpls[2] = added[0];
    st = up->update(removed, added, vpls);
    ASSERT_TRUE(st.ok()) << st.error().message;
    EXPECT_TRUE(st->rebuilt);
    EXPECT_NE(st->reason.find("fixed-point exponents"), std::string::npos) << st->reason;
    expect_identical(up->lgh(), fresh(vpls, up->lgh()), "after the flux rebuild");

    // Many more VPLs than the grid's level count was chosen for.
    added.clear();
    for (int i = 0; i < 60000; ++i) added.push_back(make_vpl(rng, lo, hi));
    vpls.insert(vpls.end(), added.begin(), added.end());
    st = up->update({}, added, vpls);
    ASSERT_TRUE(st.ok()) << st.error().message;
    EXPECT_TRUE(st->rebuilt);
    EXPECT_FALSE(st->reason.empty());
    EXPECT_EQ(up->lgh().header.levels, shared::lgh_level_count(uint32_t(vpls.size())));
    expect_identical(up->lgh(), fresh(vpls, up->lgh()), "after the count rebuild");
}

// Removing what was never added is an error, not a silent corruption: the VPL's cell holds none, or a vertex whose
// cells emptied would keep non-zero sums.
TEST(LghUpdate, RemovingUnknownVplsIsAnError) {
    std::mt19937 rng(5);
    std::vector<shared::Vpl> vpls;
    for (int i = 0; i < 500; ++i) vpls.push_back(make_vpl(rng, glm::vec3(0.0f), glm::vec3(0.4f)));
    vpls.push_back(make_vpl(rng, glm::vec3(0.9f), glm::vec3(1.0f)));
    auto up = CpuLghUpdater::build(vpls);
    ASSERT_TRUE(up.ok()) << up.error().message;
    shared::Vpl stranger = vpls.back();
    stranger.position = glm::vec3(0.7f);   // an empty part of the grid
    std::vector<shared::Vpl> all(vpls.begin(), vpls.end());
    all.pop_back();
    auto st = up->update(std::vector<shared::Vpl>{stranger}, {}, all);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error().message.find("holds no VPL"), std::string::npos) << st.error().message;

    auto up2 = CpuLghUpdater::build(vpls);
    ASSERT_TRUE(up2.ok());
    shared::Vpl twin = vpls.back();
    twin.flux *= 0.5f;   // same cell, other flux: the cell empties but its corners keep sums
    st = up2->update(std::vector<shared::Vpl>{twin}, {}, all);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error().message.find("were not the ones added"), std::string::npos) << st.error().message;
}

// The stiff cases' flux range: VPLs from 1e-6 to 1e6 in one hierarchy update bit-identically; the exponent leaves
// the smallest flux a quantum of 2^-flux_exp (stated: relative resolution at 1e-6).
TEST(LghUpdate, StiffFluxRangeUpdatesExactly) {
    std::mt19937 rng(13);
    std::vector<shared::Vpl> vpls;
    for (int i = 0; i < 3000; ++i) vpls.push_back(make_vpl(rng, glm::vec3(0.0f), glm::vec3(1.0f), 1e-6f, 1e6f));
    auto up = CpuLghUpdater::build(vpls);
    ASSERT_TRUE(up.ok()) << up.error().message;
    std::vector<shared::Vpl> removed, added;
    for (int i = 0; i < 300; ++i) {
        removed.push_back(vpls[i]);
        vpls[i].position = glm::clamp(vpls[i].position + glm::vec3(0.01f), glm::vec3(0.0f), glm::vec3(1.0f));
        vpls[i].flux *= 0.75f;
        added.push_back(vpls[i]);
    }
    auto st = up->update(removed, added, vpls);
    ASSERT_TRUE(st.ok()) << st.error().message;
    EXPECT_FALSE(st->rebuilt) << st->reason;
    expect_identical(up->lgh(), fresh(vpls, up->lgh()), "stiff range");
    // 60-bit sums less log2 of twice the count and of twice the largest flux leave 2^-26 for the flux: 1.5 % of 1e-6.
    const double quantum = std::ldexp(1.0, -up->lgh().header.flux_exp);
    EXPECT_LT(quantum / 1e-6, 2e-2) << "1e-6 flux resolved to better than 2 % (quantum " << quantum << ")";
}

}  // namespace
