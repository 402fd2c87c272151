// The Lighting Grid Hierarchy (DESIGN.md §7), shared by the GPU build (shaders/lgh/), the CPU mirror
// (render/cpu/lgh_build.cpp) and the splat: level count and spacings, grid indexing, the trilinear weights and
// per-VPL contributions, the raw per-vertex sums, the GridLight a vertex turns into, and the blending
// functions B_l(d).
//
// Levels. Level 0 = the VPLs; level l >= 1 is a cubic grid of spacing h_l = H / 2^(L-l) with
// res_l = 2^(L-l) + 1 vertices per axis, all levels sharing the corner `origin`; the top level L is one cell.
// H = 1.1 x the largest extent of the VPL bounding box, never below the caller's minimum. L: the smallest i in
// [2, 11] with (2^(i-1))^3 > 10 N, L = i - 1 (the reference demo: 1K -> 5, 100K -> 7, 1M -> 8), at most 10.
//
// Raw sums. Each stored vertex v of level l keeps, over the VPLs j with trilinear weight w_j = w_v(p_j) > 0,
// with l_j = luminance(flux_j) and d_j = (p_j - v) / h_l (vertex-relative, in grid units, |d| < 1):
//   s0 = (sum w flux, sum w)          s1 = (sum w l d, sum w l)       s2 = (sum w l d*d, sum w l |n_x|)
//   s3 = (sum w l n, sum w l |n_y|)   s4 = (sum w d, sum w l |n_z|)   (vectors per axis)
// The .w of s2..s4, the normals' absolute components, are what lgh_emission_cosine needs beside the mean normal;
// they ride in otherwise unused components, so a vertex stays 5 x vec4.
// They are raw (never normalised), so a dynamic update can subtract and add contributions. Upper levels follow
// from level 1 exactly: the level-(l+1) hat function is the level-l trilinear interpolation of itself, so a
// coarse vertex V gathers its 27 fine neighbours u = 2V + k (k in {-1,0,1}^3) with weight 2^-(nonzero k) and
// re-centres their moments (d' = (d + k) / 2); this equals scattering every VPL into every level.
#ifndef GRID_SHARED_LGH_H
#define GRID_SHARED_LGH_H
#include "color.h"
#include "lang.h"

GRID_SHARED_BEGIN

GRID_CONST uint k_lgh_max_levels = 10u;        // levels 1..10 (res 513 per axis at level 1)
GRID_CONST uint k_lgh_coord_bits = 10u;        // packed vertex coordinates: x | y << 10 | z << 20
GRID_CONST uint k_lgh_invalid_key = 0xffffffffu;
GRID_CONST float k_lgh_root_scale = 1.1f;      // H = 1.1 x the largest extent

// One grid light: what the splat draws (one instance) and shadow sampling jitters.
struct GridLight {
    vec3 centre;      // illumination centre: luminance-weighted mean VPL position (w-weighted where lum = 0)
    uint level;       // l >= 1
    vec3 intensity;   // sum w flux (W): energy is conserved, each VPL's weights sum to 1 per level
    float weight;     // sum w
    vec3 normal;      // sum w l n / sum w l, not renormalised: its length (<= 1) is a coherence factor
    uint vertex;      // storage index of its vertex (raw sums, keys); after an update, its slot (render/lgh/update.h)
    vec3 spread;      // per-axis standard deviation sigma of the VPL positions (luminance-weighted), >= 0
    float spacing;    // h_l of its level
    vec3 normal_abs;  // sum w l |n| / sum w l per axis, >= |normal| per axis, summing to [1, sqrt 3]
    uint pad0;
};

// Per level: where its vertices live in the storage and its lights in the instance buffer.
struct LghLevel {
    uint first;        // first stored vertex (raw sums, keys)
    uint count;        // stored vertices (corners of occupied cells and their coarse dilations)
    uint light_first;  // first GridLight in the instance buffer (0 after an update: lights by slot)
    uint light_count;  // non-empty vertices (weight > 0 and some intensity; after an update: stored vertices)
    uint res;          // vertices per axis, 2^(L-l) + 1
    uint row_words;    // 32-bit occupancy words per row of `res` vertices
    uint word_offset;  // first word of the level's occupancy bitmap in the concatenated bitmap
    float spacing;     // h_l
};

// What the build writes on the GPU and the host reads after the frame (levels[l - 1] is level l).
struct LghHeader {
    vec3 origin;           // grid corner, shared by every level
    float root_size;       // H
    vec3 bounds_lo;        // bounding box of the valid VPLs
    uint vpl_count;        // VPLs read (the count word)
    vec3 bounds_hi;
    uint levels;           // L (0 before a build)
    uint valid_vpls;       // finite position, finite non-negative flux
    uint invalid_vpls;     // ignored: non-finite position or non-finite or negative flux
    uint cells;            // occupied level-1 cells
    uint vertices;         // stored vertices, all levels (clamped to the capacity)
    uint lights;           // grid lights, all levels (after an update: slots in use, empty ones among them)
    uint required_vertices;  // vertices the build needed (> capacity: overflow, grow and rebuild)
    uint overflow;         // 1 when required_vertices exceeded the storage capacity
    uint heavy_vertices;   // level-1 vertices gathered in chunks (more than k VPLs in their 8 cells)
    uint heavy_chunks;
    float inv_h1;          // 1 / h_1
    float max_flux;        // largest flux component of a valid VPL
    int flux_exp;          // fixed-point scale exponents: value * 2^exp as int64
    int weight_exp;
    uint cell_words;       // words of the level-1 cell bitmap (at word 0)
    uint total_words;      // words of the concatenated bitmap (cells, then levels 1..L)
    uint fixed_point;      // 1 when the raw sums are int64 fixed point
    uint pad0;
    uint pad1;
    LghLevel level[10];
};

// ---------------------------------------------------------------------------------------------------
// Levels and grids

// L from the VPL count (0 VPLs -> 1).
GRID_FN uint lgh_level_count(uint n) {
    if (n == 0u) return 1u;
    uint i = 2u;
    // (2^(i-1))^3 = 2^(3(i-1)) compared with 10 n in 64-bit-safe steps: 10 n < 2^32 for n < 429M.
    uint target = n > 429496729u ? 0xffffffffu : n * 10u;
    while (i < 11u && (1u << (3u * (i - 1u))) <= target) i = i + 1u;
    return min(i - 1u, k_lgh_max_levels);
}

GRID_FN uint lgh_level_res(uint levels, uint level) { return (1u << (levels - level)) + 1u; }
GRID_FN uint lgh_row_words(uint res) { return (res + 31u) / 32u; }
GRID_FN uint lgh_level_words(uint res) { return res * res * lgh_row_words(res); }
// Dense vertices of a level (an upper bound on what it stores).
GRID_FN uint lgh_level_dense(uint res) { return res * res * res; }

// Root cell: H = max(1.1 x largest extent, min_size, a floor that keeps H and 1/H finite), centred on the box.
GRID_FN float lgh_root_size(vec3 lo, vec3 hi, float min_size) {
    vec3 ext = hi - lo;
    float m = max(ext.x, max(ext.y, ext.z));
    return max(max(k_lgh_root_scale * m, min_size), 1e-30f);
}

GRID_FN vec3 lgh_root_origin(vec3 lo, vec3 hi, float root_size) {
    return (lo + hi) * 0.5f - vec3(root_size * 0.5f);
}

GRID_FN float lgh_level_spacing(float root_size, uint levels, uint level) {
    return ldexp(root_size, int(level) - int(levels));
}

// Fixed-point exponents: every per-vertex sum of n contributions stays below 2^60 (2^62 while re-centring).
GRID_FN int lgh_ceil_log2(uint n) {
    if (n <= 1u) return 0;
    return findMSB(n - 1u) + 1;
}
GRID_FN int lgh_flux_exponent(float max_flux, uint n) {
    int e = 0;
    if (max_flux > 0.0f) frexp(max_flux, e);   // max_flux = m 2^e with m in [0.5, 1)
    return clamp(60 - lgh_ceil_log2(n) - e, -120, 120);
}
GRID_FN int lgh_weight_exponent(uint n) { return 60 - lgh_ceil_log2(n); }

// The header a build starts from: grid, levels and bitmap layout from the bounds of the valid VPLs (lo > hi
// when there are none), `count` VPLs read, `valid` of them usable, the largest flux component, the most levels
// the storage was sized for and the caller's minimum root size. Counts are filled in by the build.
// The same with exactly `levels` levels and the root cube of the box [lo, hi] (a grid given by the caller).
GRID_FN LghHeader lgh_init_header_levels(vec3 lo, vec3 hi, uint count, uint valid, float max_flux, uint levels,
                                         float min_size, uint fixed_point) {
    LghHeader h;
    h.root_size = lgh_root_size(lo, hi, min_size);
    h.origin = lgh_root_origin(lo, hi, h.root_size);
    h.bounds_lo = lo;
    h.bounds_hi = hi;
    h.vpl_count = count;
    h.levels = levels;
    h.valid_vpls = valid;
    h.invalid_vpls = count - valid;
    h.cells = 0u;
    h.vertices = 0u;
    h.lights = 0u;
    h.required_vertices = 0u;
    h.overflow = 0u;
    h.heavy_vertices = 0u;
    h.heavy_chunks = 0u;
    h.inv_h1 = float(1u << (levels - 1u)) / h.root_size;
    h.max_flux = max_flux;
    h.flux_exp = lgh_flux_exponent(max_flux, valid);
    h.weight_exp = lgh_weight_exponent(valid);
    uint res1 = lgh_level_res(levels, 1u);
    h.cell_words = lgh_level_words(res1);
    uint word = h.cell_words;
    for (uint l = 1u; l <= k_lgh_max_levels; l = l + 1u) {
        LghLevel lv;
        lv.first = 0u;
        lv.count = 0u;
        lv.light_first = 0u;
        lv.light_count = 0u;
        lv.res = 0u;
        lv.row_words = 0u;
        lv.word_offset = word;
        lv.spacing = 0.0f;
        if (l <= levels) {
            lv.res = lgh_level_res(levels, l);
            lv.row_words = lgh_row_words(lv.res);
            lv.spacing = lgh_level_spacing(h.root_size, levels, l);
            word = word + lgh_level_words(lv.res);
        }
        h.level[l - 1u] = lv;
    }
    h.total_words = word;
    h.fixed_point = fixed_point;
    h.pad0 = 0u;
    h.pad1 = 0u;
    return h;
}

GRID_FN LghHeader lgh_init_header(vec3 lo, vec3 hi, uint count, uint valid, float max_flux, uint max_levels,
                                  float min_size, uint fixed_point) {
    if (valid == 0u) {
        lo = vec3(0.0f);
        hi = vec3(0.0f);
    }
    uint levels = min(lgh_level_count(valid), max(max_levels, 1u));
    return lgh_init_header_levels(lo, hi, count, valid, max_flux, levels, min_size, fixed_point);
}

// The grid a dynamically updated hierarchy keeps across updates (issue D1; render/cpu/lgh_update.h,
// render/lgh/update.h): the root cube of the VPLs' bounds grown on every side by `margin` x their largest extent
// (at least min_size), and fixed-point exponents with room for lgh_update_max_valid(valid) VPLs of flux up to
// 2 x max_flux, so small motions and moderate growth never force a rebuild. The header's bounds are the grown box.
GRID_FN uint lgh_update_max_valid(uint valid) { return max(valid > 0x7fffffffu ? 0xffffffffu : 2u * valid, 2u); }
GRID_FN LghHeader lgh_update_header(vec3 lo, vec3 hi, uint count, uint valid, float max_flux, uint max_levels,
                                    float min_size, float margin) {
    if (valid > 0u) {
        vec3 ext = hi - lo;
        float grow = margin * max(max(ext.x, max(ext.y, ext.z)), min_size);
        lo = lo - vec3(grow);
        hi = hi + vec3(grow);
    }
    LghHeader h = lgh_init_header(lo, hi, count, valid, max_flux, max_levels, min_size, 1u);
    h.flux_exp = lgh_flux_exponent(2.0f * max_flux, lgh_update_max_valid(valid));
    h.weight_exp = lgh_weight_exponent(lgh_update_max_valid(valid));
    return h;
}

// Grid coordinates of p at a level (inv_h = 1/h_l): its cell (clamped to the level's res-1 cells) and the
// position inside the cell, f in [0, 1]^3.
GRID_FN uvec3 lgh_locate(vec3 p, vec3 origin, float inv_h, uint res, GRID_OUT(vec3) f) {
    vec3 q = (p - origin) * inv_h;
    vec3 c = clamp(floor(q), vec3(0.0f), vec3(float(res - 2u)));
    f = clamp(q - c, vec3(0.0f), vec3(1.0f));
    return uvec3(c);
}

// Key of a level-1 cell (cells per axis r = res - 1) in parity-major order: the 8 parity classes
// (x&1 | (y&1) << 1 | (z&1) << 2) one after the other, each in x-fastest order of the halved coordinates. Two
// cells of one class share no vertex, so the build adds a class's cells to their corners without conflicts.
GRID_FN uint lgh_cell_half(uint res) { return max((res - 1u) / 2u, 1u); }
GRID_FN uint lgh_cell_key(uvec3 c, uint res) {
    uint h = lgh_cell_half(res);
    uint parity = (c.x & 1u) | ((c.y & 1u) << 1u) | ((c.z & 1u) << 2u);
    return parity * h * h * h + (c.x >> 1u) + h * ((c.y >> 1u) + h * (c.z >> 1u));
}
GRID_FN uint lgh_key_class(uint key, uint res) {
    uint h = lgh_cell_half(res);
    return key / (h * h * h);
}
GRID_FN uvec3 lgh_cell_from_key(uint key, uint res) {
    uint h = lgh_cell_half(res);
    uint h3 = h * h * h;
    uint parity = key / h3;
    uint rem = key % h3;
    uvec3 half_c = uvec3(rem % h, (rem / h) % h, rem / (h * h));
    return half_c * 2u + uvec3(parity & 1u, (parity >> 1u) & 1u, parity >> 2u);
}

// Bit of vertex (or cell) c in a level's occupancy bitmap: rows of `res` bits padded to whole words.
GRID_FN uint lgh_bit_index(uvec3 c, uint res, uint row_words) {
    return (c.z * res + c.y) * row_words * 32u + c.x;
}

GRID_FN uint lgh_pack_vertex(uvec3 v) { return v.x | (v.y << 10u) | (v.z << 20u); }
GRID_FN uvec3 lgh_unpack_vertex(uint k) { return uvec3(k & 1023u, (k >> 10u) & 1023u, (k >> 20u) & 1023u); }

// ---------------------------------------------------------------------------------------------------
// Contributions and raw sums

struct LghSums {
    vec4 s0;   // (sum w flux, sum w)
    vec4 s1;   // (sum w l d, sum w l)
    vec4 s2;   // (sum w l d^2, sum w l |n_x|)
    vec4 s3;   // (sum w l n, sum w l |n_y|)
    vec4 s4;   // (sum w d, sum w l |n_z|)
};

GRID_FN LghSums lgh_sums_zero() {
    LghSums s;
    s.s0 = vec4(0.0f);
    s.s1 = vec4(0.0f);
    s.s2 = vec4(0.0f);
    s.s3 = vec4(0.0f);
    s.s4 = vec4(0.0f);
    return s;
}

GRID_FN bool lgh_is_finite(float x) { return !isnan(x) && !isinf(x); }

// A VPL takes part when its position and flux are finite and its flux is non-negative.
GRID_FN bool lgh_vpl_valid(vec3 p, vec3 flux) {
    return lgh_is_finite(p.x) && lgh_is_finite(p.y) && lgh_is_finite(p.z) && lgh_is_finite(flux.x) &&
           lgh_is_finite(flux.y) && lgh_is_finite(flux.z) && flux.x >= 0.0f && flux.y >= 0.0f && flux.z >= 0.0f;
}

// Trilinear weight of corner o (components 0/1) of the cell for position f inside it.
GRID_FN float lgh_corner_weight(vec3 f, uvec3 o) {
    GRID_PRECISE float wx = o.x != 0u ? f.x : 1.0f - f.x;
    GRID_PRECISE float wy = o.y != 0u ? f.y : 1.0f - f.y;
    GRID_PRECISE float wz = o.z != 0u ? f.z : 1.0f - f.z;
    GRID_PRECISE float w = (wx * wy) * wz;
    return w;
}

// The contribution of one VPL (position f in its cell, flux, luminance lum, normal n) to corner o of its cell.
// Every product is `precise` on the GPU so the fixed-point build quantises the very same floats as the CPU.
GRID_FN LghSums lgh_contribution(vec3 f, uvec3 o, vec3 flux, float lum, vec3 n) {
    LghSums c;
    GRID_PRECISE float w = lgh_corner_weight(f, o);
    GRID_PRECISE float wl = w * lum;
    GRID_PRECISE vec3 d = f - vec3(o);
    GRID_PRECISE vec3 wld = d * wl;
    GRID_PRECISE vec3 wld2 = wld * d;
    GRID_PRECISE vec3 wf = flux * w;
    GRID_PRECISE vec3 wln = n * wl;
    GRID_PRECISE vec3 wd = d * w;
    GRID_PRECISE vec3 wla = abs(n) * wl;
    c.s0 = vec4(wf.x, wf.y, wf.z, w);
    c.s1 = vec4(wld.x, wld.y, wld.z, wl);
    c.s2 = vec4(wld2.x, wld2.y, wld2.z, wla.x);
    c.s3 = vec4(wln.x, wln.y, wln.z, wla.y);
    c.s4 = vec4(wd.x, wd.y, wd.z, wla.z);
    return c;
}

GRID_FN void lgh_sums_add(GRID_INOUT(LghSums) s, LghSums c) {
    s.s0 = s.s0 + c.s0;
    s.s1 = s.s1 + c.s1;
    s.s2 = s.s2 + c.s2;
    s.s3 = s.s3 + c.s3;
    s.s4 = s.s4 + c.s4;
}

// Fine vertex u = 2V + k of level l seen from coarse vertex V of level l+1: its sums re-centred on V in the
// coarse grid units (d' = (d + k) / 2), times the restriction weight 2^-(nonzero components of k).
GRID_FN LghSums lgh_restrict(LghSums f, ivec3 k) {
    vec3 kf = vec3(k);
    int nz = (k.x != 0 ? 1 : 0) + (k.y != 0 ? 1 : 0) + (k.z != 0 ? 1 : 0);
    float c = ldexp(1.0f, -nz);
    vec3 p1 = vec3(f.s1.x, f.s1.y, f.s1.z);
    vec3 p2 = vec3(f.s2.x, f.s2.y, f.s2.z);
    vec3 p4 = vec3(f.s4.x, f.s4.y, f.s4.z);
    float sl = f.s1.w;
    float sw = f.s0.w;
    vec3 q1 = (p1 + kf * sl) * (0.5f * c);
    vec3 q2 = (p2 + 2.0f * kf * p1 + kf * kf * sl) * (0.25f * c);
    vec3 q4 = (p4 + kf * sw) * (0.5f * c);
    LghSums r;
    r.s0 = f.s0 * c;
    r.s1 = vec4(q1.x, q1.y, q1.z, sl * c);
    r.s2 = vec4(q2.x, q2.y, q2.z, f.s2.w * c);
    r.s3 = f.s3 * c;
    r.s4 = vec4(q4.x, q4.y, q4.z, f.s4.w * c);
    return r;
}

// A vertex is drawn when it has weight and some intensity.
GRID_FN bool lgh_sums_emit(LghSums s) {
    return s.s0.w > 0.0f && max(s.s0.x, max(s.s0.y, s.s0.z)) > 0.0f;
}

// The grid light of vertex v (grid coordinates) of a level with spacing h, from its raw sums (float).
GRID_FN GridLight lgh_make_light(LghSums s, uint level, uvec3 v, float h, vec3 origin, uint vertex) {
    GridLight g;
    float w = s.s0.w;
    float sl = s.s1.w;
    vec3 m = vec3(0.0f);
    vec3 var = vec3(0.0f);
    vec3 nrm = vec3(0.0f);
    vec3 nabs = vec3(0.0f);
    if (sl > 0.0f) {
        float inv = 1.0f / sl;
        m = vec3(s.s1.x, s.s1.y, s.s1.z) * inv;
        var = vec3(s.s2.x, s.s2.y, s.s2.z) * inv - m * m;
        nrm = vec3(s.s3.x, s.s3.y, s.s3.z) * inv;
        nabs = clamp(vec3(s.s2.w, s.s3.w, s.s4.w) * inv, vec3(0.0f), vec3(1.0f));
    } else if (w > 0.0f) {
        m = vec3(s.s4.x, s.s4.y, s.s4.z) * (1.0f / w);
    }
    m = clamp(m, vec3(-1.0f), vec3(1.0f));
    var = max(var, vec3(0.0f));
    // The averaged normal's length is at most 1; float sums of many VPLs can round it a little above.
    float len2 = dot(nrm, nrm);
    if (len2 > 1.0f) nrm = nrm * (1.0f / sqrt(len2));
    g.centre = origin + (vec3(v) + m) * h;
    g.level = level;
    g.intensity = vec3(s.s0.x, s.s0.y, s.s0.z);
    g.weight = w;
    g.normal = nrm;
    g.vertex = vertex;
    g.spread = sqrt(var) * h;
    g.spacing = h;
    g.normal_abs = max(nabs, abs(nrm));
    g.pad0 = 0u;
    return g;
}

// Whether a grid light adds light (lgh_sums_emit of its sums): the splat skips the others. After a dynamic update
// the instance buffer holds a light per vertex slot, and a slot whose vertex does not emit, or is gone, holds one
// of weight 0 (lgh_empty_light).
GRID_FN bool lgh_light_emits(GridLight g) {
    return g.weight > 0.0f && max(g.intensity.x, max(g.intensity.y, g.intensity.z)) > 0.0f;
}
GRID_FN GridLight lgh_empty_light(uint level, uint vertex) {
    GridLight g;
    g.centre = vec3(0.0f);
    g.level = level;
    g.intensity = vec3(0.0f);
    g.weight = 0.0f;
    g.normal = vec3(0.0f);
    g.vertex = vertex;
    g.spread = vec3(0.0f);
    g.spacing = 0.0f;
    g.normal_abs = vec3(0.0f);
    g.pad0 = 0u;
    return g;
}

// ---------------------------------------------------------------------------------------------------
// Blending functions (DESIGN.md §7): r_l = alpha h_l, with h_0 = h_1 / 2 for level 0 (raw VPLs).
// Piecewise linear in the distance d to the light's centre: the finest drawn level is 1 for d < r, a middle
// level ramps up on [r/2, r] and down on [r, 2r], the top level stays 1 for d >= r (its support is unbounded).
// Since r_{l+1} = 2 r_l, the weights of levels min_level..top sum to 1 at every d >= 0.

GRID_FN float lgh_radius(float alpha, float h1, uint level) {
    return ldexp(alpha * h1, int(level) - 1);
}

GRID_FN float lgh_blend(float d, uint level, uint min_level, uint top_level, float r) {
    if (d < r) {
        if (level == min_level) return 1.0f;
        return clamp((d - 0.5f * r) / (0.5f * r), 0.0f, 1.0f);
    }
    if (level >= top_level) return 1.0f;
    return clamp((2.0f * r - d) / r, 0.0f, 1.0f);
}

// Distance beyond which B_l is 0 (the proxy's extent): 2 r, unbounded (negative) for the top level.
GRID_FN float lgh_support(uint level, uint top_level, float r) {
    return level >= top_level ? -1.0f : 2.0f * r;
}

GRID_SHARED_END
#endif
