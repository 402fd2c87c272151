// The LGH splat (DESIGN.md §7), shared by the GPU's light volumes (shaders/splat/) and the CPU mirror
// (render/cpu/cpu_lgh_splat.cpp): what one grid light adds to one receiver, and the screen rectangle that
// bounds the light's support on the GPU.
//
// A grid light of level l adds B_l(d) · vpl_radiance(centre, normal, intensity, x) at a receiver x, d = |x −
// centre|, with r_l = alpha · h_l (level 0, the raw VPLs, uses h_0 = h_1 / 2). Its support is the sphere of
// radius 2 r_l except for the top level, which reaches every receiver.
#ifndef GRID_SHARED_LGH_SPLAT_H
#define GRID_SHARED_LGH_SPLAT_H
#include "lang.h"
#include "lgh.h"
#include "vpl.h"

GRID_SHARED_BEGIN

// The splat's parameters (push constants on the GPU).
struct SplatParams {
    float alpha;       // r_l = alpha h_l
    float h1;          // spacing of level 1
    float eps2;        // G-term bound ε² (the same as the brute-force VPL sum's)
    uint min_level;    // finest level drawn: 0 = raw VPLs near the receiver, else 1
    uint top_level;    // L
    uint profile;      // emission profile of the hierarchy's lights: k_lgh_profile_cosine (VPLs) or _isotropic
    uint pad1, pad2;
};

// A light's screen quad, written once per light by pass lgh-splat-quads (shaders/splat/quads.comp) and read by
// the splat's vertex shader for each corner.
struct SplatQuad {
    vec4 rect;       // NDC x0, y0, x1, y1 (splat_rect; moved into its tile when interleaving); x0 > x1: not drawn
    float near_z;    // the quad's depth in a single draw and in far culling's first draw (0 when full screen)
    float far_z;     // its depth in far culling's second draw (splat_far_depth; bounded supports only)
    uint bounded;    // 1: a bounded support (not the top level)
    uint pad;
};

// Emission profiles. A hierarchy holds lights of one profile: VPLs are cosine emitters about their (averaged)
// normal; point lights entering a hierarchy as many-light members (issue 18) emit isotropically, so their
// hierarchy is built separately and splatted with the isotropic profile (vpl.h: isotropic_radiance).
GRID_CONST uint k_lgh_profile_cosine = 0u;
GRID_CONST uint k_lgh_profile_isotropic = 1u;

// B_l(d) of a light of `level` centred at `centre` seen from x.
GRID_FN float lgh_splat_blend(SplatParams p, uint level, vec3 centre, vec3 x) {
    float r = lgh_radius(p.alpha, p.h1, level);
    return lgh_blend(length(x - centre), level, p.min_level, p.top_level, r);
}

// The clamped cosine a grid light emits with toward the unit direction u (from the light to the receiver): an
// estimate of the mean over its VPLs of max(0, n_j·u) from their mean normal n̄ = `normal` and the mean of their
// absolute components A = `normal_abs` (both luminance-weighted). The mean lies between two bounds:
//   lower  max(0, n̄·u)                      (Jensen: the clamped cosine is convex; exact when the normals agree)
//   upper  ½ (n̄·u + A·|u|) = Σ_a mean(max(0, n_a)) max(0, u_a) + mean(max(0, -n_a)) max(0, -u_a)
//          (max(0, n·u) <= Σ_a max(0, n_a u_a); exact when every normal is along an axis)
// Their integrals over the sphere are π|n̄| and π ΣA, the mean's is π, so the blend lower + s (upper - lower) with
// s = (1 - |n̄|) / (ΣA - |n̄|) keeps the light's energy and is exact for equal normals of any orientation (raw VPLs
// included: s = 0), for axis-aligned surfaces meeting in a cell (floor-wall corners, ΣA = 1: s = 1) and for the
// two sides of a thin wall; it never emits where the upper bound is 0 (behind every one of its surfaces).
// Measured on cornell (100K VPLs, 256², unshadowed LGH against the brute-force sum, relmse): alpha 1 0.049 ->
// 0.019, alpha 2 0.0102 -> 0.0040, against the lobe about n̄ / sqrt(|n̄|) used before, which lost much of the light
// of cells where surfaces meet at an angle and nearly all of a thin wall's (its two sides' normals cancel).
GRID_FN float lgh_emission_cosine(vec3 normal, vec3 normal_abs, vec3 u) {
    float nu = dot(normal, u);
    float lower = max(nu, 0.0f);
    float upper = max(0.5f * (nu + dot(normal_abs, abs(u))), lower);
    float len = length(normal);
    float spread = normal_abs.x + normal_abs.y + normal_abs.z - len;
    float s = spread > 1e-6f ? clamp((1.0f - len) / spread, 0.0f, 1.0f) : 0.0f;
    return lower + s * (upper - lower);
}

// The unshadowed radiance at x (normal n, albedo) of a light at `centre` of the given profile: a cosine emitter
// (lgh_emission_cosine of its mean normal and mean absolute normal; a raw VPL passes n and |n|), or an
// isotropic one (the normals are ignored). `intensity` is the flux it stands for. The G-term is bounded as in
// vpl_radiance (ε²).
GRID_FN vec3 lgh_light_radiance(uint profile, vec3 centre, vec3 normal, vec3 normal_abs, vec3 intensity, vec3 x,
                                vec3 n, vec3 albedo, float eps2) {
    if (profile == k_lgh_profile_isotropic) return isotropic_radiance(centre, intensity, x, n, albedo, eps2);
    vec4 e = emitter_direction(centre, x);
    if (e.w <= 0.0f) return vec3(0.0f);
    vec3 w = vec3(e.x, e.y, e.z);
    return emitter_radiance(intensity, albedo, max(dot(n, w), 0.0f), lgh_emission_cosine(normal, normal_abs, -w), e.w,
                            eps2);
}

// B_l(d) · the light's unshadowed radiance at x (normal n, albedo): 0 when B <= 0 or the light is behind x.
GRID_FN vec3 lgh_splat_radiance(SplatParams p, uint level, vec3 centre, vec3 normal, vec3 normal_abs, vec3 intensity,
                                vec3 x, vec3 n, vec3 albedo) {
    float b = lgh_splat_blend(p, level, centre, x);
    if (!(b > 0.0f)) return vec3(0.0f);
    return lgh_light_radiance(p.profile, centre, normal, normal_abs, intensity, x, n, albedo, p.eps2) * b;
}

// Extent of a light's support: 2 r_l, negative (unbounded) for the top level.
GRID_FN float lgh_splat_support(SplatParams p, uint level) {
    return lgh_support(level, p.top_level, lgh_radius(p.alpha, p.h1, level));
}

// Row i of a column-major 4x4 matrix.
GRID_FN vec4 splat_matrix_row(mat4 m, int i) { return vec4(m[0][i], m[1][i], m[2][i], m[3][i]); }

// The NDC interval [lo, hi] along one axis covered by the projection of the sphere (c, radius) through the
// clip-space row `row` and the w row `wrow`: the planes row − t·wrow tangent to the sphere. Only valid when
// the sphere lies entirely in front of the eye (clip w > radius · |wrow.xyz|).
GRID_FN vec2 splat_sphere_interval(vec4 row, vec4 wrow, vec3 c, float radius) {
    vec4 ch = vec4(c.x, c.y, c.z, 1.0f);
    float a = dot(row, ch);
    float b = dot(wrow, ch);
    vec3 u = vec3(row.x, row.y, row.z);
    vec3 v = vec3(wrow.x, wrow.y, wrow.z);
    float r2 = radius * radius;
    float qa = b * b - r2 * dot(v, v);
    float qb = a * b - r2 * dot(u, v);
    float qc = a * a - r2 * dot(u, u);
    float s = sqrt(max(qb * qb - qa * qc, 0.0f));
    return vec2((qb - s) / qa, (qb + s) / qa);
}

// The screen rectangle (NDC x0, y0, x1, y1) that bounds the light's support seen through view_proj: the whole
// screen for the top level and when the eye is inside or near the sphere; x0 > x1 when it is off screen.
// `pad` widens a bounded rectangle (NDC units) against rounding.
GRID_FN vec4 splat_rect(mat4 view_proj, vec3 centre, float support, vec2 pad) {
    vec4 full = vec4(-1.0f, -1.0f, 1.0f, 1.0f);
    if (support < 0.0f) return full;
    vec4 r3 = splat_matrix_row(view_proj, 3);
    float w = dot(r3, vec4(centre.x, centre.y, centre.z, 1.0f));
    float wn = length(vec3(r3.x, r3.y, r3.z));
    if (w < -support * wn) return vec4(1.0f, 1.0f, -1.0f, -1.0f);   // behind the eye
    if (w <= support * wn * 1.001f) return full;                     // the eye is inside or on the sphere
    vec2 ix = splat_sphere_interval(splat_matrix_row(view_proj, 0), r3, centre, support);
    vec2 iy = splat_sphere_interval(splat_matrix_row(view_proj, 1), r3, centre, support);
    vec4 rect = vec4(ix.x - pad.x, iy.x - pad.y, ix.y + pad.x, iy.y + pad.y);
    if (rect.x > 1.0f || rect.y > 1.0f || rect.z < -1.0f || rect.w < -1.0f) return vec4(1.0f, 1.0f, -1.0f, -1.0f);
    return clamp(rect, vec4(-1.0f), vec4(1.0f));
}

// The depth (NDC z) of the support sphere's point nearest the eye along the view axis, for a depth test that
// rejects receivers in front of the sphere. Only meaningful for a bounded rectangle (the sphere in front of the
// eye); below 0 when the sphere crosses the near plane (depth clamp keeps it).
GRID_FN float splat_near_depth(mat4 view_proj, vec3 centre, float support) {
    vec4 r3 = splat_matrix_row(view_proj, 3);
    vec3 forward = normalize(vec3(r3.x, r3.y, r3.z));
    vec3 p = centre - forward * support;
    vec4 c = view_proj * vec4(p.x, p.y, p.z, 1.0f);
    return c.w > 0.0f ? c.z / c.w : 0.0f;
}

// The depth (NDC z) of the support sphere's point farthest from the eye along the view axis: receivers behind it
// lie outside the support (B = 0). A draw with a "greater or equal" depth test against it skips them (lights in
// free space, supports that hold the eye and are drawn full screen). 1 (no culling) when that point
// is not in front of the eye; beyond the far plane depth clamp keeps it at 1.
GRID_FN float splat_far_depth(mat4 view_proj, vec3 centre, float support) {
    vec4 r3 = splat_matrix_row(view_proj, 3);
    vec3 forward = normalize(vec3(r3.x, r3.y, r3.z));
    vec3 p = centre + forward * (support * 1.001f);
    vec4 c = view_proj * vec4(p.x, p.y, p.z, 1.0f);
    return c.w > 0.0f ? min(c.z / c.w, 1.0f) : 1.0f;
}

// Tile culling of the splat's quads (pass lgh-splat-tiles, then lgh-splat-quads). Per k_splat_tile² pixels of
// the splat's image, the bounding box of the receivers there (world space; lo > hi: no receiver). A light adds
// nothing to a receiver at distance >= its support (B = 0), so a quad need not cover a tile whose box lies that
// far from the light's centre. The margin covers the rounding of the distances.
GRID_CONST uint k_splat_tile = 4u;
GRID_CONST uint k_splat_tile_max = 256u;   // a quad over more tiles than this is kept whole (bounded work per light)
GRID_CONST float k_splat_tile_margin = 1e-5f;

struct SplatTile {
    vec4 lo;   // xyz: least receiver coordinates
    vec4 hi;   // xyz: greatest
};

// Tiles across and down an image of the given size.
GRID_FN uvec2 splat_tile_grid(uvec2 image) { return (image + uvec2(k_splat_tile - 1u)) / k_splat_tile; }

GRID_FN bool splat_tile_reaches(SplatTile t, vec3 centre, float support) {
    vec3 lo = vec3(t.lo.x, t.lo.y, t.lo.z), hi = vec3(t.hi.x, t.hi.y, t.hi.z);
    if (lo.x > hi.x) return false;
    vec3 q = clamp(centre, lo, hi);
    vec3 d = q - centre;
    float limit = support * (1.0f + k_splat_tile_margin);
    return dot(d, d) < limit * limit;
}

// ---------------------------------------------------------------------------------------------------
// Interleaved sampling (issue L5): n x n tiles of tw x th = ceil(W/n) x ceil(H/n) pixels each, side by side in a
// de-interleaved image of n tw x n th pixels. Screen pixel (x, y) lives in tile (x mod n, y mod n) at
// ((x mod n) tw + x / n, (y mod n) th + y / n); the padding (tile pixels whose screen pixel is beyond W or H)
// holds no geometry. Light j of each level (j = its index within the level; raw VPL j at level 0) lights only
// tile j mod n^2 (tile t = (t mod n, t / n)), its contribution x n^2. The shadow hash of a pixel is always its
// SCREEN index y W + x, wherever the pixel lives; slots are indexed by the de-interleaved pixel.
// n = 1 is the identity layout (tw = W, th = H).

struct InterleaveLayout {
    uint n;
    uint width, height;     // screen W, H
    uint tile_w, tile_h;    // ceil(W / n), ceil(H / n)
};

GRID_FN InterleaveLayout interleave_layout(uint n, uint width, uint height) {
    InterleaveLayout l;
    l.n = max(n, 1u);
    l.width = width;
    l.height = height;
    l.tile_w = (width + l.n - 1u) / l.n;
    l.tile_h = (height + l.n - 1u) / l.n;
    return l;
}

// The de-interleaved image's size.
GRID_FN uint interleave_image_width(InterleaveLayout l) { return l.n * l.tile_w; }
GRID_FN uint interleave_image_height(InterleaveLayout l) { return l.n * l.tile_h; }

// Where screen pixel (x, y) lives in the de-interleaved image.
GRID_FN uvec2 interleave_tile_pixel(InterleaveLayout l, uvec2 screen) {
    return uvec2((screen.x % l.n) * l.tile_w + screen.x / l.n, (screen.y % l.n) * l.tile_h + screen.y / l.n);
}

// The screen pixel of de-interleaved pixel d (beyond W or H in the padding).
GRID_FN uvec2 interleave_screen_pixel(InterleaveLayout l, uvec2 d) {
    return uvec2((d.x % l.tile_w) * l.n + d.x / l.tile_w, (d.y % l.tile_h) * l.n + d.y / l.tile_h);
}

// The index the shadow hash uses for de-interleaved pixel d: its screen pixel's y W + x.
GRID_FN uint interleave_hash_pixel(InterleaveLayout l, uvec2 d) {
    uvec2 s = interleave_screen_pixel(l, d);
    return s.y * l.width + s.x;
}

// The tile (0 .. n^2 - 1) of light j of a level, and the tile of de-interleaved pixel d.
GRID_FN uint interleave_light_tile(uint n, uint j) { return j % (n * n); }
GRID_FN uint interleave_pixel_tile(InterleaveLayout l, uvec2 d) { return (d.y / l.tile_h) * l.n + d.x / l.tile_w; }

// The factor of a light's contribution: n^2 (exactly 1 when n = 1).
GRID_FN float interleave_scale(uint n) { return float(n * n); }

// The geometry-aware filter after re-interleaving: a separable Gaussian (sigma 1.25 px, 9 taps) whose walk from the
// centre along each axis stops at the first pair of neighbours with a discontinuity between them. The width is
// measured (`gridlight bench interleave`, cornell ~100K VPLs, 4x4, relmse vs IR with visibility over n = 1's, one
// frame): sigma 1.0 / 1.25 / 1.5 / 2.0 / 3.0 gave 1.33 / 1.15 / 1.24 / 1.65 / 2.36 at 640x360 (0.89 / 0.91 at
// 256^2 for 1.25 / 1.5): the error of the wider kernels is blur of the steep near-field light at edges and corners,
// not the n x n pattern. Weighting the n tile phases equally instead (each phase its own mean) was worse at every
// width (2.9-3.1), as the phases reached only by far taps then count fully.
GRID_CONST int k_interleave_filter_radius = 4;

GRID_FN float interleave_filter_tap(int k) {
    int a = abs(k);
    if (a == 0) return 1.0f;
    if (a == 1) return 0.726149f;
    if (a == 2) return 0.278037f;
    if (a == 3) return 0.056135f;
    if (a == 4) return 0.005976f;
    return 0.0f;
}

GRID_FN bool interleave_filter_receiver(float position_w, vec3 albedo) {
    return position_w > 0.0f && max(albedo.x, max(albedo.y, albedo.z)) > 0.0f;
}

GRID_FN vec3 interleave_demodulate(vec3 v, vec3 albedo) {
    return vec3(albedo.x > 0.0f ? v.x / albedo.x : 0.0f, albedo.y > 0.0f ? v.y / albedo.y : 0.0f,
                albedo.z > 0.0f ? v.z / albedo.z : 0.0f);
}

// A discontinuity between neighbours p and q (distance to the eye z, normal n, geometry flags g): geometry on
// one side only, a relative depth step |z_p - z_q| / min(z_p, z_q) above depth_threshold, or 1 - n_p.n_q above
// normal_threshold.
GRID_FN bool interleave_discontinuity(bool g_p, bool g_q, float z_p, float z_q, vec3 n_p, vec3 n_q,
                                      float depth_threshold, float normal_threshold) {
    if (g_p != g_q) return true;
    if (!g_p) return false;
    if (abs(z_p - z_q) > depth_threshold * min(z_p, z_q)) return true;
    return 1.0f - dot(n_p, n_q) > normal_threshold;
}

GRID_SHARED_END
#endif
