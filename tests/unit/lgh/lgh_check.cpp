#include "tests/unit/lgh/lgh_check.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <sstream>

#include "tests/support/gpu_test.h"

namespace lgh_test {

using render::lgh::Accumulation;
using render::lgh::LghParams;
using render::lgh::LghRunner;
using render::lgh::LghStorage;

rt::Result<Built> build_gpu(render::vk::Context& ctx, const std::vector<shared::Vpl>& vpls, const LghParams& params,
                            uint32_t capacity, int64_t count, const render::lgh::LghGrid& grid) {
    const uint32_t n = count < 0 ? uint32_t(vpls.size()) : uint32_t(count);
    const uint32_t cap = std::max<uint32_t>({capacity, uint32_t(vpls.size()), 1u});
    GL_TRY_ASSIGN(render::lgh::VplBuffers bufs, render::lgh::upload_vpls(ctx, vpls, n, cap));
    LghStorage storage;
    LghRunner runner(ctx, test::pipeline_cache(ctx));
    GL_TRY_ASSIGN(render::lgh::LghRun run, runner.build(bufs.vpls, bufs.count, cap, storage, params, grid));
    GL_TRY_ASSIGN(Built b, download(ctx, storage, run.header));
    b.run = std::move(run);
    return b;
}

rt::Result<Built> download(render::vk::Context& ctx, const LghStorage& storage, const shared::LghHeader& h) {
    Built b;
    b.header = h;
    GL_TRY_ASSIGN(b.lights, storage.read_lights(ctx, b.header));
    b.header = storage.build_light_ranges(b.header, b.lights);   // after an update, as a build lays them out
    GL_TRY_ASSIGN(b.keys, storage.read_keys(ctx, b.header));
    if (h.fixed_point) {
        GL_TRY_ASSIGN(b.fixed, storage.read_fixed(ctx, b.header));
    } else {
        GL_TRY_ASSIGN(b.sums, storage.read_sums(ctx, b.header));
    }
    return b;
}

rt::Result<render::cpu::CpuLgh> build_cpu(const std::vector<shared::Vpl>& vpls, const LghParams& params,
                                          const shared::LghHeader* grid, uint32_t count) {
    render::cpu::CpuLghOptions o;
    o.accumulation = params.accumulation;
    o.min_root_size = params.min_root_size;
    o.chunk = params.chunk;
    o.max_levels = shared::lgh_level_count(uint32_t(vpls.size()));
    return render::cpu::build_lgh_cpu(std::span<const shared::Vpl>(vpls.data(), std::min<size_t>(count, vpls.size())), o,
                                      grid);
}

std::string check_invariants(const std::vector<shared::Vpl>& vpls, uint32_t count, const shared::LghHeader& h,
                             const std::vector<shared::GridLight>& lights, const std::vector<uint32_t>& keys) {
    std::ostringstream err;
    double flux[3] = {0, 0, 0};
    uint32_t valid = 0;
    for (uint32_t i = 0; i < std::min<size_t>(count, vpls.size()); ++i) {
        const shared::Vpl& v = vpls[i];
        if (!shared::lgh_vpl_valid(v.position, v.flux)) continue;
        ++valid;
        for (int c = 0; c < 3; ++c) flux[c] += v.flux[c];
    }
    if (h.valid_vpls != valid) err << "header counts " << h.valid_vpls << " valid VPLs, expected " << valid << "\n";
    if (h.lights != lights.size()) err << "header counts " << h.lights << " lights, downloaded " << lights.size() << "\n";
    uint32_t next = 0;
    for (uint32_t l = 1; l <= h.levels; ++l) {
        const shared::LghLevel& lv = h.level[l - 1];
        if (lv.light_first != next) err << "level " << l << " lights start at " << lv.light_first << ", expected " << next << "\n";
        next = lv.light_first + lv.light_count;
        double sum[3] = {0, 0, 0};
        for (uint32_t i = lv.light_first; i < lv.light_first + lv.light_count && i < lights.size(); ++i) {
            const shared::GridLight& g = lights[i];
            if (g.level != l) {
                err << "light " << i << " has level " << g.level << " in level " << l << "'s range\n";
                break;
            }
            for (int c = 0; c < 3; ++c) sum[c] += g.intensity[c];
            const float hh = lv.spacing;
            if (g.vertex >= keys.size()) {
                err << "light " << i << " names vertex " << g.vertex << " of " << keys.size() << "\n";
                break;
            }
            const glm::vec3 vp = h.origin + glm::vec3(shared::lgh_unpack_vertex(keys[g.vertex])) * hh;
            const glm::vec3 d = glm::abs(g.centre - vp);
            const float tol = hh * (1.0f + 1e-5f) + 1e-6f * glm::length(vp);
            if (!(d.x <= tol && d.y <= tol && d.z <= tol))
                err << "level " << l << " light " << i << ": centre " << d.x << "," << d.y << "," << d.z
                    << " from its vertex, h = " << hh << "\n";
            for (int c = 0; c < 3; ++c) {
                if (!std::isfinite(g.spread[c]) || g.spread[c] < 0.0f || g.spread[c] > hh * 1.00001f)
                    err << "level " << l << " light " << i << ": spread " << g.spread[c] << " (h = " << hh << ")\n";
                if (!std::isfinite(g.intensity[c]) || g.intensity[c] < 0.0f)
                    err << "level " << l << " light " << i << ": intensity " << g.intensity[c] << "\n";
            }
            if (!(glm::length(g.normal) <= 1.0001f)) err << "level " << l << " light " << i << ": |normal| " << glm::length(g.normal) << "\n";
            if (!(g.weight > 0.0f)) err << "level " << l << " light " << i << ": weight " << g.weight << "\n";
            if (err.tellp() > 4000) return err.str();
        }
        for (int c = 0; c < 3; ++c)
            if (!(std::abs(sum[c] - flux[c]) <= 1e-4 * flux[c]))
                err << "level " << l << " channel " << c << ": sum I = " << sum[c] << ", sum flux = " << flux[c]
                    << " (relative " << (sum[c] - flux[c]) / std::max(flux[c], 1e-300) << ")\n";
    }
    if (next != lights.size()) err << "level ranges cover " << next << " of " << lights.size() << " lights\n";
    return err.str();
}

std::string compare_headers(const shared::LghHeader& a, const shared::LghHeader& b) {
    std::ostringstream os;
    if (a.levels != b.levels) os << "levels " << a.levels << " vs " << b.levels << "\n";
    if (a.cells != b.cells) os << "cells " << a.cells << " vs " << b.cells << "\n";
    if (a.vertices != b.vertices) os << "vertices " << a.vertices << " vs " << b.vertices << "\n";
    if (a.lights != b.lights) os << "lights " << a.lights << " vs " << b.lights << "\n";
    for (uint32_t l = 0; l < std::min(a.levels, b.levels); ++l) {
        const shared::LghLevel &x = a.level[l], &y = b.level[l];
        if (x.first != y.first || x.count != y.count || x.light_first != y.light_first || x.light_count != y.light_count)
            os << "level " << l + 1 << ": vertices " << x.first << "+" << x.count << " vs " << y.first << "+" << y.count
               << ", lights " << x.light_first << "+" << x.light_count << " vs " << y.light_first << "+" << y.light_count << "\n";
    }
    return os.str();
}

namespace {

// |a - b| <= rel x scale, per component.
bool close(float a, float b, double scale, double rel) { return std::abs(double(a) - double(b)) <= rel * scale + 1e-30; }

// Absolute resolution of fixed-point sums (0 for float builds): flux- and luminance-weighted sums are known to
// `flux` (a few quanta 2^-flux_exp per rounding step), weights to `weight`.
struct Quanta {
    double flux = 0, weight = 0;
};
Quanta quanta_of(const shared::LghHeader& h, bool fixed) {
    if (!fixed) return {};
    // Each level adds < 1 quantum per fine neighbour (27) and scatter-all < 1 per VPL contribution: bound both.
    const double k = 32.0 * h.levels + 8.0 * double(h.valid_vpls);
    return {k * std::ldexp(1.0, -h.flux_exp), k * std::ldexp(1.0, -h.weight_exp)};
}
Quanta g_quanta;

std::string compare_sums(const shared::LghSums& a, const shared::LghSums& b, double rel) {
    const double si = std::max({std::abs(b.s0.x), std::abs(b.s0.y), std::abs(b.s0.z)}) + g_quanta.flux / std::max(rel, 1e-12);
    const double sw = std::abs(b.s0.w) + g_quanta.weight / std::max(rel, 1e-12);
    const double sl = std::abs(b.s1.w) + g_quanta.flux / std::max(rel, 1e-12);
    const glm::vec4 va[5] = {a.s0, a.s1, a.s2, a.s3, a.s4}, vb[5] = {b.s0, b.s1, b.s2, b.s3, b.s4};
    const double scale[5][4] = {{si, si, si, sw}, {sl, sl, sl, sl}, {sl, sl, sl, sl}, {sl, sl, sl, sl}, {sw, sw, sw, sl}};
    for (int r = 0; r < 5; ++r)
        for (int c = 0; c < 4; ++c)
            if (!close(va[r][c], vb[r][c], scale[r][c], rel)) {
                std::ostringstream os;
                os << "s" << r << "[" << c << "] " << va[r][c] << " vs " << vb[r][c] << " (scale " << scale[r][c] << ")";
                return os.str();
            }
    return {};
}

std::string compare_lights(const shared::GridLight& a, const shared::GridLight& b, double rel) {
    std::ostringstream os;
    const double h = b.spacing;
    const double si = std::max({std::abs(b.intensity.x), std::abs(b.intensity.y), std::abs(b.intensity.z)}) +
                      g_quanta.flux / std::max(rel, 1e-12);
    // Centre, normal and spread are ratios over the luminance: fixed point resolves them to quanta / luminance.
    rel += g_quanta.flux / std::max(double(shared::luminance(b.intensity)), 1e-30);
    if (a.level != b.level || a.vertex != b.vertex) os << "level/vertex " << a.level << "/" << a.vertex << " vs " << b.level << "/" << b.vertex;
    for (int c = 0; c < 3; ++c) {
        if (!close(a.centre[c], b.centre[c], h, rel)) os << " centre[" << c << "] " << a.centre[c] << " vs " << b.centre[c];
        if (!close(a.intensity[c], b.intensity[c], si, rel)) os << " intensity[" << c << "] " << a.intensity[c] << " vs " << b.intensity[c];
        if (!close(a.normal[c], b.normal[c], 1.0, rel)) os << " normal[" << c << "] " << a.normal[c] << " vs " << b.normal[c];
        if (!(std::abs(double(a.spread[c]) * a.spread[c] - double(b.spread[c]) * b.spread[c]) <= rel * h * h))
            os << " spread[" << c << "] " << a.spread[c] << " vs " << b.spread[c];
    }
    if (!close(a.weight, b.weight, std::abs(b.weight), rel)) os << " weight " << a.weight << " vs " << b.weight;
    return os.str();
}

template <class GetA, class GetB>
std::string compare_all(const shared::LghHeader& ha, const shared::LghHeader& hb, const std::vector<uint32_t>& ka,
                        const std::vector<uint32_t>& kb, GetA sums_a, GetB sums_b, size_t nsums,
                        const std::vector<shared::GridLight>& la, const std::vector<shared::GridLight>& lb, double rel,
                        bool fixed, bool bitwise) {
    std::string e = compare_headers(ha, hb);
    if (!e.empty()) return e;
    if (ka != kb) return "vertex keys differ";
    std::ostringstream os;
    int bad = 0;
    for (size_t i = 0; i < nsums && bad < 10; ++i) {
        std::string d;
        if (fixed) {
            const shared::LghFixed x = sums_a.fixed(i), y = sums_b.fixed(i);
            if (std::memcmp(&x, &y, sizeof(x)) != 0) d = "fixed-point sums differ";
        } else if (bitwise) {
            const shared::LghSums x = sums_a.sums(i), y = sums_b.sums(i);
            if (std::memcmp(&x, &y, sizeof(x)) != 0) d = "float sums differ in their bits";
        } else {
            d = compare_sums(sums_a.sums(i), sums_b.sums(i), rel);
        }
        if (!d.empty()) {
            os << "vertex " << i << ": " << d << "\n";
            ++bad;
        }
    }
    if (la.size() != lb.size()) {
        os << la.size() << " vs " << lb.size() << " lights\n";
        return os.str();
    }
    for (size_t i = 0; i < la.size() && bad < 20; ++i) {
        std::string d;
        if (bitwise && !fixed) {
            if (std::memcmp(&la[i], &lb[i], sizeof(la[i])) != 0) d = "bits differ";
        } else {
            d = compare_lights(la[i], lb[i], fixed ? std::max(rel, 1e-6) : rel);
        }
        if (!d.empty()) {
            os << "light " << i << ": " << d << "\n";
            ++bad;
        }
    }
    return os.str();
}

struct GpuSums {
    const Built& b;
    shared::LghSums sums(size_t i) const { return b.sums[i]; }
    shared::LghFixed fixed(size_t i) const { return b.fixed[i]; }
};

struct CpuSums {
    const render::cpu::CpuLgh& c;
    std::vector<std::pair<uint32_t, uint32_t>> index;   // storage index -> (level, i)
    explicit CpuSums(const render::cpu::CpuLgh& cpu) : c(cpu) {
        for (uint32_t l = 0; l < cpu.levels.size(); ++l)
            for (uint32_t i = 0; i < cpu.levels[l].keys.size(); ++i) index.emplace_back(l, i);
    }
    shared::LghSums sums(size_t i) const { return c.levels[index[i].first].sums[index[i].second]; }
    shared::LghFixed fixed(size_t i) const { return c.levels[index[i].first].fixed[index[i].second]; }
};

}  // namespace

std::string compare(const Built& gpu, const render::cpu::CpuLgh& cpu, double rel) {
    std::vector<uint32_t> keys;
    for (const auto& l : cpu.levels) keys.insert(keys.end(), l.keys.begin(), l.keys.end());
    const bool fixed = gpu.header.fixed_point != 0;
    const size_t n = fixed ? gpu.fixed.size() : gpu.sums.size();
    if (n != keys.size()) return rt::str("GPU stores ", n, " vertices, the mirror ", keys.size());
    return compare_all(gpu.header, cpu.header, gpu.keys, keys, GpuSums{gpu}, CpuSums(cpu), n, gpu.lights, cpu.lights, rel,
                       fixed, rel == 0.0);
}

std::string compare(const Built& a, const Built& b, double rel) {
    const bool fixed = a.header.fixed_point != 0;
    const size_t n = fixed ? a.fixed.size() : a.sums.size();
    if (fixed != (b.header.fixed_point != 0)) return "one build is fixed point, the other float";
    if (n != (fixed ? b.fixed.size() : b.sums.size())) return "vertex counts differ";
    if (fixed && rel > 0.0) {
        // Compare fixed-point builds through their dequantised sums, to their quantisation.
        g_quanta = quanta_of(a.header, true);
        Built fa = a, fb = b;
        for (const auto& f : a.fixed) fa.sums.push_back(shared::lgh_dequantize(f, a.header.flux_exp, a.header.weight_exp));
        for (const auto& f : b.fixed) fb.sums.push_back(shared::lgh_dequantize(f, b.header.flux_exp, b.header.weight_exp));
        std::string e = compare_all(a.header, b.header, a.keys, b.keys, GpuSums{fa}, GpuSums{fb}, n, a.lights, b.lights,
                                    rel, false, false);
        g_quanta = {};
        return e;
    }
    return compare_all(a.header, b.header, a.keys, b.keys, GpuSums{a}, GpuSums{b}, n, a.lights, b.lights, rel, fixed,
                       rel == 0.0);
}

shared::Vpl make_vpl(std::mt19937& rng, glm::vec3 lo, glm::vec3 hi, float flux_lo, float flux_hi, uint32_t slot) {
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    shared::Vpl v{};
    v.position = lo + (hi - lo) * glm::vec3(u(rng), u(rng), u(rng));
    v.normal = glm::normalize(glm::vec3(u(rng) - 0.5f, u(rng) - 0.5f, u(rng) + 0.1f));
    const float f = flux_lo * std::pow(flux_hi / flux_lo, u(rng));
    v.flux = glm::vec3(f, f * u(rng), f * (0.5f + 0.5f * u(rng)));
    v.slot = slot;
    return v;
}

void random_change(std::mt19937& rng, std::vector<shared::Vpl>& vpls, std::vector<shared::Vpl>& removed,
                   std::vector<shared::Vpl>& added, glm::vec3 lo, glm::vec3 hi, uint32_t emitters) {
    removed.clear();
    added.clear();
    std::uniform_int_distribution<int> kind(0, 4);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    const int k = kind(rng);
    std::vector<size_t> picked;
    if (k == 0 || k == 4) {   // one emitter's VPLs
        const uint32_t e = std::uniform_int_distribution<uint32_t>(0, emitters - 1)(rng);
        for (size_t i = 0; i < vpls.size(); ++i)
            if (vpls[i].emitter == e) picked.push_back(i);
    } else if (k == 1 || k == 2) {   // scattered
        std::uniform_int_distribution<size_t> any(0, vpls.size() - 1);
        for (int i = 0; i < 40; ++i) picked.push_back(any(rng));
        std::sort(picked.begin(), picked.end());
        picked.erase(std::unique(picked.begin(), picked.end()), picked.end());
    }
    const glm::vec3 offset = 0.02f * (hi - lo) * glm::vec3(u(rng), u(rng), u(rng));
    const float scale = 0.5f + 0.5f * (u(rng) + 1.0f) * 0.5f;   // [0.5, 1]: stays within the exponents
    std::vector<shared::Vpl> keep;
    std::vector<bool> gone(vpls.size(), false);
    for (size_t i : picked) {
        removed.push_back(vpls[i]);
        gone[i] = true;
        shared::Vpl v = vpls[i];
        if (k == 0 || k == 1) v.position = glm::clamp(v.position + offset, lo, hi);   // moved
        if (k == 4) v.flux *= scale;                                                   // dimmed
        if (k != 2) added.push_back(v);                                                // k == 2: removed only
    }
    if (k == 3) {   // new VPLs
        for (int i = 0; i < 60; ++i) {
            shared::Vpl v = make_vpl(rng, lo, hi);
            v.emitter = emitters - 1;
            added.push_back(v);
        }
    }
    for (size_t i = 0; i < vpls.size(); ++i)
        if (!gone[i]) keep.push_back(vpls[i]);
    keep.insert(keep.end(), added.begin(), added.end());
    vpls = std::move(keep);
}

}  // namespace lgh_test
