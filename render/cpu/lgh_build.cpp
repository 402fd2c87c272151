#include "render/cpu/lgh_build.h"
#include "render/cpu/lgh_gather.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>

namespace render::cpu {
namespace {

using glm::ivec3;
using glm::uvec3;
using glm::vec3;

struct Bounds {
    vec3 lo{3.4e38f}, hi{-3.4e38f};
    uint32_t valid = 0;
    float max_flux = 0.0f;
};

Bounds reduce_bounds(std::span<const shared::Vpl> vpls) {
    return tbb::parallel_reduce(
        tbb::blocked_range<size_t>(0, vpls.size(), 4096), Bounds{},
        [&](const tbb::blocked_range<size_t>& r, Bounds b) {
            for (size_t i = r.begin(); i < r.end(); ++i) {
                const shared::Vpl& v = vpls[i];
                if (!shared::lgh_vpl_valid(v.position, v.flux)) continue;
                b.lo = glm::min(b.lo, v.position);
                b.hi = glm::max(b.hi, v.position);
                b.max_flux = std::max(b.max_flux, std::max(v.flux.x, std::max(v.flux.y, v.flux.z)));
                ++b.valid;
            }
            return b;
        },
        [](Bounds a, const Bounds& b) {
            a.lo = glm::min(a.lo, b.lo);
            a.hi = glm::max(a.hi, b.hi);
            a.max_flux = std::max(a.max_flux, b.max_flux);
            a.valid += b.valid;
            return a;
        });
}

// Linear index of a vertex in bitmap order (z, then y, then x).
uint64_t linear(uvec3 v, uint32_t res) { return (uint64_t(v.z) * res + v.y) * res + v.x; }
uvec3 from_linear(uint64_t k, uint32_t res) {
    return uvec3(uint32_t(k % res), uint32_t((k / res) % res), uint32_t(k / (uint64_t(res) * res)));
}

struct Record {
    vec3 f, flux, normal;
};

template <class Acc>
struct Ops;

template <>
struct Ops<shared::LghSums> {
    int fe, we;
    static shared::LghSums zero() { return shared::lgh_sums_zero(); }
    void contrib(shared::LghSums& a, const shared::LghSums& c) const { shared::lgh_sums_add(a, c); }
    static void add(shared::LghSums& a, const shared::LghSums& b) { shared::lgh_sums_add(a, b); }
    static shared::LghSums restrict(const shared::LghSums& f, ivec3 k) { return shared::lgh_restrict(f, k); }
    shared::LghSums to_sums(const shared::LghSums& s) const { return s; }
};

template <>
struct Ops<shared::LghFixed> {
    int fe, we;
    static shared::LghFixed zero() { return shared::lgh_fixed_zero(); }
    void contrib(shared::LghFixed& a, const shared::LghSums& c) const { shared::lgh_fixed_add(a, shared::lgh_quantize(c, fe, we)); }
    static void add(shared::LghFixed& a, const shared::LghFixed& b) { shared::lgh_fixed_add(a, b); }
    static shared::LghFixed restrict(const shared::LghFixed& f, ivec3 k) { return shared::lgh_fixed_restrict(f, k); }
    shared::LghSums to_sums(const shared::LghFixed& f) const { return shared::lgh_dequantize(f, fe, we); }
};

template <class Acc, class Level>
auto& sums_of(Level& l) {
    if constexpr (std::is_same_v<Acc, shared::LghFixed>) return l.fixed;
    else return l.sums;
}

// Per-level ranges, vertex and light counts and the grid lights, in storage order, from the levels' keys and sums.
template <class Acc>
void finish_levels(CpuLgh& out) {
    shared::LghHeader& h = out.header;
    const Ops<Acc> ops{h.flux_exp, h.weight_exp};
    const uint32_t levels = h.levels;
    out.lights.clear();
    uint32_t first = 0, light_first = 0;
    for (uint32_t l = 1; l <= shared::k_lgh_max_levels; ++l) {
        shared::LghLevel& lv = h.level[l - 1];
        if (l > levels) {
            lv.first = lv.count = lv.light_first = lv.light_count = 0;
            continue;
        }
        CpuLghLevel& cl = out.levels[l - 1];
        cl.level = l;
        cl.res = lv.res;
        cl.spacing = lv.spacing;
        lv.first = first;
        lv.count = uint32_t(cl.keys.size());
        lv.light_first = light_first;
        const std::vector<Acc>& sums = sums_of<Acc>(cl);
        for (size_t i = 0; i < cl.keys.size(); ++i) {
            const bool emit = [&] {
                if constexpr (std::is_same_v<Acc, shared::LghFixed>) return shared::lgh_fixed_emit(sums[i]);
                else return shared::lgh_sums_emit(sums[i]);
            }();
            if (!emit) continue;
            out.lights.push_back(shared::lgh_make_light(ops.to_sums(sums[i]), l, shared::lgh_unpack_vertex(cl.keys[i]),
                                                        lv.spacing, h.origin, first + uint32_t(i)));
        }
        lv.light_count = uint32_t(out.lights.size()) - light_first;
        light_first = uint32_t(out.lights.size());
        first += lv.count;
    }
    h.vertices = h.required_vertices = first;
    h.lights = uint32_t(out.lights.size());
    h.overflow = 0;
}

template <class Acc>
void build_levels(CpuLgh& out, std::span<const shared::Vpl> vpls, const CpuLghOptions& opt) {
    shared::LghHeader& h = out.header;
    const Ops<Acc> ops{h.flux_exp, h.weight_exp};
    const uint32_t levels = h.levels;
    const uint32_t res1 = h.level[0].res;

    // Keys and records of the valid VPLs, sorted by (cell key, slot): the GPU's stable radix order.
    std::vector<uint64_t> order;
    order.reserve(vpls.size());
    std::vector<Record> rec(vpls.size());
    std::vector<uint32_t> key_of(vpls.size(), shared::k_lgh_invalid_key);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, vpls.size(), 4096), [&](const tbb::blocked_range<size_t>& r) {
        for (size_t i = r.begin(); i < r.end(); ++i) {
            const shared::Vpl& v = vpls[i];
            if (!shared::lgh_vpl_valid(v.position, v.flux)) continue;
            vec3 f;
            const uvec3 c = shared::lgh_locate(v.position, h.origin, h.inv_h1, res1, f);
            key_of[i] = shared::lgh_cell_key(c, res1);
            rec[i] = {f, v.flux, v.normal};
        }
    });
    for (size_t i = 0; i < vpls.size(); ++i)
        if (key_of[i] != shared::k_lgh_invalid_key) order.push_back((uint64_t(key_of[i]) << 32) | i);
    tbb::parallel_sort(order.begin(), order.end());
    std::vector<Record> sorted(order.size());
    tbb::parallel_for(size_t(0), order.size(), [&](size_t j) { sorted[j] = rec[uint32_t(order[j])]; });

    // Occupied cells (runs of equal keys) in key order.
    std::vector<uint32_t> cell_keys, run_start;
    for (size_t j = 0; j < order.size(); ++j) {
        const uint32_t k = uint32_t(order[j] >> 32);
        if (j == 0 || uint32_t(order[j - 1] >> 32) != k) {
            cell_keys.push_back(k);
            run_start.push_back(uint32_t(j));
        }
    }
    run_start.push_back(uint32_t(order.size()));
    h.cells = uint32_t(cell_keys.size());

    // Level 1: the corners of the occupied cells.
    out.levels.assign(levels, {});
    {
        std::vector<uint64_t> lin;
        lin.reserve(cell_keys.size() * 8);
        for (uint32_t k : cell_keys) {
            const uvec3 c = shared::lgh_cell_from_key(k, res1);
            for (uint32_t o = 0; o < 8; ++o) lin.push_back(linear(c + uvec3(o & 1u, (o >> 1) & 1u, o >> 2), res1));
        }
        tbb::parallel_sort(lin.begin(), lin.end());
        lin.erase(std::unique(lin.begin(), lin.end()), lin.end());
        CpuLghLevel& l1 = out.levels[0];
        l1.keys.resize(lin.size());
        for (size_t i = 0; i < lin.size(); ++i) l1.keys[i] = shared::lgh_pack_vertex(from_linear(lin[i], res1));
    }
    {
        // Per occupied cell, the sums of each of its 8 corners over its VPLs in sorted order (a cell with more than
        // `chunk` VPLs chunk by chunk, the chunks then in order); every vertex then adds its cells' corner sums in
        // parity-class order 0..7: the GPU's order (shaders/lgh/level1.glsl).
        const uint32_t chunk = std::max(opt.chunk, 64u);
        std::vector<std::array<Acc, 8>> corner(cell_keys.size());
        tbb::parallel_for(tbb::blocked_range<size_t>(0, cell_keys.size(), 64), [&](const tbb::blocked_range<size_t>& r) {
            for (size_t ci = r.begin(); ci < r.end(); ++ci) {
                const uint32_t b = run_start[ci], e = run_start[ci + 1];
                for (uint32_t o = 0; o < 8; ++o) {
                    const uvec3 ob(o & 1u, (o >> 1) & 1u, o >> 2);
                    auto sum = [&](uint32_t j0, uint32_t j1) {
                        Acc acc = ops.zero();
                        for (uint32_t j = j0; j < j1; ++j) {
                            const Record& rr = sorted[j];
                            ops.contrib(acc, shared::lgh_contribution(rr.f, ob, rr.flux, shared::luminance(rr.flux), rr.normal));
                        }
                        return acc;
                    };
                    if (e - b > chunk) {
                        Acc acc = ops.zero();
                        for (uint32_t j = b; j < e; j += chunk) ops.add(acc, sum(j, std::min(j + chunk, e)));
                        corner[ci][o] = acc;
                    } else {
                        corner[ci][o] = sum(b, e);
                    }
                }
            }
        });
        CpuLghLevel& l1 = out.levels[0];
        std::vector<Acc>& sums = sums_of<Acc>(l1);
        sums.assign(l1.keys.size(), ops.zero());
        tbb::parallel_for(tbb::blocked_range<size_t>(0, l1.keys.size(), 256), [&](const tbb::blocked_range<size_t>& r) {
            for (size_t i = r.begin(); i < r.end(); ++i) {
                const uvec3 u = shared::lgh_unpack_vertex(l1.keys[i]);
                Acc acc = ops.zero();
                for (uint32_t p = 0; p < 8; ++p) {
                    // The adjacent cell u - o of parity class p.
                    const uvec3 ob((u.x ^ p) & 1u, (u.y ^ (p >> 1)) & 1u, (u.z ^ (p >> 2)) & 1u);
                    if (u.x < ob.x || u.y < ob.y || u.z < ob.z) continue;
                    const uvec3 c = u - ob;
                    if (c.x > res1 - 2 || c.y > res1 - 2 || c.z > res1 - 2) continue;
                    const uint32_t key = shared::lgh_cell_key(c, res1);
                    auto it = std::lower_bound(cell_keys.begin(), cell_keys.end(), key);
                    if (it == cell_keys.end() || *it != key) continue;
                    const uint32_t o = ob.x | (ob.y << 1) | (ob.z << 2);
                    ops.add(acc, corner[size_t(it - cell_keys.begin())][o]);
                }
                sums[i] = acc;
            }
        });
    }

    // Upper levels: coarse V is stored when a fine vertex 2V + k (k in {-1,0,1}^3) is; gathered in the GPU's
    // k order.
    for (uint32_t l = 2; l <= levels; ++l) {
        const CpuLghLevel& fl = out.levels[l - 2];
        CpuLghLevel& cl = out.levels[l - 1];
        const uint32_t fres = h.level[l - 2].res, cres = h.level[l - 1].res;
        std::vector<uint64_t> fine_lin(fl.keys.size());
        for (size_t i = 0; i < fl.keys.size(); ++i) fine_lin[i] = linear(shared::lgh_unpack_vertex(fl.keys[i]), fres);
        std::vector<uint64_t> lin;
        lin.reserve(fl.keys.size() * 2);
        for (uint32_t k : fl.keys) {
            const uvec3 u = shared::lgh_unpack_vertex(k);
            uint32_t lo[3], hi[3];
            for (int a = 0; a < 3; ++a) {
                lo[a] = u[a] / 2;
                hi[a] = (u[a] + 1) / 2;
            }
            for (uint32_t z = lo[2]; z <= hi[2]; ++z)
                for (uint32_t y = lo[1]; y <= hi[1]; ++y)
                    for (uint32_t x = lo[0]; x <= hi[0]; ++x) lin.push_back(linear(uvec3(x, y, z), cres));
        }
        tbb::parallel_sort(lin.begin(), lin.end());
        lin.erase(std::unique(lin.begin(), lin.end()), lin.end());
        cl.keys.resize(lin.size());
        for (size_t i = 0; i < lin.size(); ++i) cl.keys[i] = shared::lgh_pack_vertex(from_linear(lin[i], cres));
        const std::vector<Acc>& fsums = sums_of<Acc>(fl);
        std::vector<Acc>& csums = sums_of<Acc>(cl);
        csums.assign(cl.keys.size(), ops.zero());
        tbb::parallel_for(tbb::blocked_range<size_t>(0, cl.keys.size(), 256), [&](const tbb::blocked_range<size_t>& r) {
            for (size_t i = r.begin(); i < r.end(); ++i) {
                Acc acc = ops.zero();
                gather_coarse(shared::lgh_unpack_vertex(cl.keys[i]), fres, [&](uvec3 u) -> const Acc* {
                    auto it = std::lower_bound(fine_lin.begin(), fine_lin.end(), linear(u, fres));
                    return it == fine_lin.end() || *it != linear(u, fres) ? nullptr : &fsums[size_t(it - fine_lin.begin())];
                }, acc);
                csums[i] = acc;
            }
        });
    }

    finish_levels<Acc>(out);
}

}  // namespace

void finish_lgh_cpu(CpuLgh& out) {
    if (out.header.fixed_point) finish_levels<shared::LghFixed>(out);
    else finish_levels<shared::LghSums>(out);
}

rt::Result<CpuLgh> build_lgh_cpu(std::span<const shared::Vpl> vpls, const CpuLghOptions& options,
                                 const shared::LghHeader* grid) {
    if (vpls.size() > 0xffffffffull) return rt::Error{"lgh mirror: more than 2^32 VPLs"};
    const Bounds b = reduce_bounds(vpls);
    const uint32_t count = uint32_t(vpls.size());
    const uint32_t max_levels =
        options.max_levels ? std::min(options.max_levels, shared::k_lgh_max_levels) : shared::lgh_level_count(count);
    const uint32_t fixed = options.accumulation == lgh::Accumulation::fixed64 ? 1u : 0u;
    CpuLgh out;
    out.header = shared::lgh_init_header(b.lo, b.hi, count, b.valid, b.max_flux, max_levels, options.min_root_size, fixed);
    if (grid) {
        if (grid->levels < 1 || grid->levels > shared::k_lgh_max_levels)
            return rt::Error{rt::str("lgh mirror: the given header has ", grid->levels, " levels")};
        if (grid->valid_vpls != b.valid)
            return rt::Error{rt::str("lgh mirror: the given header counts ", grid->valid_vpls, " valid VPLs, the VPLs have ",
                                     b.valid)};
        // The GPU's grid: origin, H, 1/h_1, L, exponents and bitmap layout, with the counts cleared.
        shared::LghHeader h = *grid;
        h.cells = h.vertices = h.lights = h.required_vertices = h.overflow = h.heavy_vertices = h.heavy_chunks = 0;
        h.fixed_point = fixed;
        out.header = h;
    }
    if (fixed) build_levels<shared::LghFixed>(out, vpls, options);
    else build_levels<shared::LghSums>(out, vpls, options);
    return out;
}

}  // namespace render::cpu
