// The CPU mirror of the LGH build (render/cpu/lgh_build): every level equals scattering every VPL into that
// level directly (the gather from the level below is exact), computed here independently in double precision;
// fixed point agrees with float and does not depend on the VPL order; the invariants hold on degenerate inputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

#include "render/cpu/lgh_build.h"
#include "render/lgh/synthetic.h"
#include "tests/unit/lgh/lgh_check.h"

namespace {

using render::cpu::CpuLgh;
using render::cpu::CpuLghOptions;
using render::lgh::Accumulation;

// Direct scatter of every valid VPL into level l, in double precision: the reference the hierarchy must equal.
struct Ref {
    double w = 0, wl = 0, wf[3] = {0, 0, 0}, wld[3] = {0, 0, 0}, wld2[3] = {0, 0, 0}, wln[3] = {0, 0, 0}, wd[3] = {0, 0, 0};
    double n = 0, fmax = 0, lmax = 0;   // contributing VPLs, their largest flux component and luminance
};
std::map<uint32_t, Ref> scatter_level(const std::vector<shared::Vpl>& vpls, const shared::LghHeader& h, uint32_t l) {
    std::map<uint32_t, Ref> out;
    const double hl = h.level[l - 1].spacing;
    const int cells = int(h.level[l - 1].res) - 1;
    for (const shared::Vpl& v : vpls) {
        if (!shared::lgh_vpl_valid(v.position, v.flux)) continue;
        double q[3];
        int c[3];
        for (int a = 0; a < 3; ++a) {
            q[a] = (double(v.position[a]) - double(h.origin[a])) / hl;
            c[a] = std::clamp(int(std::floor(q[a])), 0, cells - 1);
        }
        const double lum = 0.2126 * v.flux.x + 0.7152 * v.flux.y + 0.0722 * v.flux.z;
        for (int o = 0; o < 8; ++o) {
            const int u[3] = {c[0] + (o & 1), c[1] + ((o >> 1) & 1), c[2] + (o >> 2)};
            double w = 1.0, d[3];
            for (int a = 0; a < 3; ++a) {
                d[a] = q[a] - u[a];
                w *= std::max(0.0, 1.0 - std::abs(d[a]));
            }
            if (w == 0.0) continue;
            Ref& r = out[shared::lgh_pack_vertex(glm::uvec3(u[0], u[1], u[2]))];
            r.n += 1;
            r.fmax = std::max({r.fmax, double(v.flux.x), double(v.flux.y), double(v.flux.z)});
            r.lmax = std::max(r.lmax, lum);
            r.w += w;
            r.wl += w * lum;
            for (int a = 0; a < 3; ++a) {
                r.wf[a] += w * v.flux[a];
                r.wld[a] += w * lum * d[a];
                r.wld2[a] += w * lum * d[a] * d[a];
                r.wln[a] += w * lum * v.normal[a];
                r.wd[a] += w * d[a];
            }
        }
    }
    return out;
}

CpuLgh mirror(const std::vector<shared::Vpl>& vpls, Accumulation acc) {
    CpuLghOptions o;
    o.accumulation = acc;
    o.min_root_size = 1e-2f;
    auto r = render::cpu::build_lgh_cpu(vpls, o);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
    return r.ok() ? std::move(*r) : CpuLgh{};
}

std::vector<shared::GridLight> level_lights(const CpuLgh& c, uint32_t l) {
    const shared::LghLevel& lv = c.header.level[l - 1];
    return {c.lights.begin() + lv.light_first, c.lights.begin() + lv.light_first + lv.light_count};
}

TEST(LghMirror, EveryLevelEqualsTheDirectScatterOfTheVpls) {
    const auto vpls = render::lgh::synthetic_room_vpls(3000, 11);
    const CpuLgh c = mirror(vpls, Accumulation::float32);
    ASSERT_EQ(c.header.levels, 5u);
    for (uint32_t l = 1; l <= c.header.levels; ++l) {
        const auto ref = scatter_level(vpls, c.header, l);
        const render::cpu::CpuLghLevel& lv = c.levels[l - 1];
        // Every vertex with weight is stored (stored vertices without weight have all-zero sums).
        size_t matched = 0;
        for (size_t i = 0; i < lv.keys.size(); ++i) {
            const shared::LghSums& s = lv.sums[i];
            auto it = ref.find(lv.keys[i]);
            if (it == ref.end()) {
                EXPECT_EQ(s.s0.w, 0.0f) << "level " << l << " vertex " << i;
                continue;
            }
            ++matched;
            const Ref& r = it->second;
            // Relative 2e-5, plus what float grid coordinates allow: each VPL's offset from a vertex is known to
            // ~1e-6 cells (its float position), so each of its weights to ~3e-6.
            const double tol = 2e-5, abs_w = 1e-5 * r.n, abs_f = abs_w * r.fmax, abs_l = abs_w * r.lmax;
            ASSERT_NEAR(s.s0.w, r.w, tol * r.w + abs_w) << "level " << l;
            ASSERT_NEAR(s.s1.w, r.wl, tol * r.wl + abs_l) << "level " << l;
            for (int a = 0; a < 3; ++a) {
                ASSERT_NEAR(s.s0[a], r.wf[a], tol * r.wf[a] + abs_f) << "level " << l;
                ASSERT_NEAR(s.s1[a], r.wld[a], tol * r.wl + abs_l) << "level " << l;
                ASSERT_NEAR(s.s2[a], r.wld2[a], tol * r.wl + abs_l) << "level " << l;
                ASSERT_NEAR(s.s3[a], r.wln[a], tol * r.wl + abs_l) << "level " << l;
                ASSERT_NEAR(s.s4[a], r.wd[a], tol * r.w + abs_w) << "level " << l;
            }
        }
        EXPECT_EQ(matched, ref.size()) << "level " << l << ": vertices with weight missing from the storage";
    }
    std::vector<uint32_t> keys;
    for (const auto& l : c.levels) keys.insert(keys.end(), l.keys.begin(), l.keys.end());
    EXPECT_EQ(lgh_test::check_invariants(vpls, uint32_t(vpls.size()), c.header, c.lights, keys), "");
}

TEST(LghMirror, FixedPointAgreesWithFloatAndIgnoresTheVplOrder) {
    auto vpls = render::lgh::synthetic_room_vpls(5000, 12);
    const CpuLgh f = mirror(vpls, Accumulation::float32);
    const CpuLgh x = mirror(vpls, Accumulation::fixed64);
    ASSERT_EQ(f.lights.size(), x.lights.size());
    // Fixed point resolves luminance-weighted sums to q = 2^-flux_exp (one exponent for the whole hierarchy),
    // so a light's centre is known to about N q / (its luminance) of h, besides float rounding.
    const double q = std::ldexp(1.0, -x.header.flux_exp), n = double(vpls.size());
    for (size_t i = 0; i < f.lights.size(); ++i) {
        const shared::GridLight &a = f.lights[i], &b = x.lights[i];
        ASSERT_EQ(a.vertex, b.vertex);
        const double lum = shared::luminance(a.intensity);
        for (int c = 0; c < 3; ++c) {
            ASSERT_NEAR(a.intensity[c], b.intensity[c], 1e-5 * a.intensity[c] + n * q);
            ASSERT_NEAR(a.centre[c], b.centre[c], a.spacing * (1e-5 + 2.0 * n * q / lum)) << "luminance " << lum;
        }
    }
    // A permutation of the VPLs (ids kept) changes nothing in fixed point.
    std::mt19937 rng(5);
    std::shuffle(vpls.begin(), vpls.end(), rng);
    const CpuLgh y = mirror(vpls, Accumulation::fixed64);
    ASSERT_EQ(y.levels.size(), x.levels.size());
    for (size_t l = 0; l < x.levels.size(); ++l) {
        ASSERT_EQ(y.levels[l].keys, x.levels[l].keys);
        ASSERT_EQ(std::memcmp(y.levels[l].fixed.data(), x.levels[l].fixed.data(), x.levels[l].fixed.size() * sizeof(shared::LghFixed)), 0)
            << "level " << l + 1;
    }
    ASSERT_EQ(std::memcmp(y.lights.data(), x.lights.data(), x.lights.size() * sizeof(shared::GridLight)), 0);
}

TEST(LghMirror, InvariantsHoldOnDegenerateInputs) {
    std::vector<std::pair<const char*, std::vector<shared::Vpl>>> cases;
    shared::Vpl base{{1, 2, 3}, 0, {0, 0, 1}, 0, {0.5f, 0.25f, 0.125f}, 0};
    cases.push_back({"empty", {}});
    cases.push_back({"one", {base}});
    cases.push_back({"one point", std::vector<shared::Vpl>(5000, base)});
    auto plane = render::lgh::synthetic_room_vpls(4000, 13);
    for (auto& v : plane) v.position.z = 2.5f;
    cases.push_back({"one plane", plane});
    auto dark = render::lgh::synthetic_room_vpls(2000, 14);
    for (auto& v : dark) v.flux = glm::vec3(0.0f);
    cases.push_back({"zero flux", dark});
    std::vector<shared::Vpl> wide;
    for (int i = 0; i < 1000; ++i) {
        shared::Vpl v = base;
        v.position = glm::vec3(float(i % 10), float((i / 10) % 10), float(i / 100)) * 1e-3f;
        wide.push_back(v);
    }
    base.position = glm::vec3(1e5f, 0, 0);
    wide.push_back(base);
    cases.push_back({"extent 1e5, detail 1e-3", wide});
    for (auto& [name, vpls] : cases)
        for (Accumulation acc : {Accumulation::float32, Accumulation::fixed64}) {
            const CpuLgh c = mirror(vpls, acc);
            std::vector<uint32_t> keys;
            for (const auto& l : c.levels) keys.insert(keys.end(), l.keys.begin(), l.keys.end());
            EXPECT_EQ(lgh_test::check_invariants(vpls, uint32_t(vpls.size()), c.header, c.lights, keys), "") << name;
            if (vpls.empty() || std::string(name) == "zero flux") {
                EXPECT_EQ(c.lights.size(), 0u) << name;
            }
            if (std::string(name) == "one") {
                // One VPL: every level holds it at its position, with its whole flux.
                for (uint32_t l = 1; l <= c.header.levels; ++l) {
                    glm::vec3 sum(0.0f);
                    for (const auto& g : level_lights(c, l)) {
                        sum += g.intensity;
                        EXPECT_LT(glm::length(g.centre - vpls[0].position), 1e-5f) << name;
                        EXPECT_LE(std::max({g.spread.x, g.spread.y, g.spread.z}), 1e-3f * g.spacing);
                    }
                    EXPECT_NEAR(sum.x, 0.5f, 1e-6f);
                }
            }
        }
}

}  // namespace
