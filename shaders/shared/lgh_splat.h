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
    uint pad0, pad1, pad2;
};

// B_l(d) of a light of `level` centred at `centre` seen from x.
GRID_FN float lgh_splat_blend(SplatParams p, uint level, vec3 centre, vec3 x) {
    float r = lgh_radius(p.alpha, p.h1, level);
    return lgh_blend(length(x - centre), level, p.min_level, p.top_level, r);
}

// B_l(d) · the light's unshadowed radiance at x (normal n, albedo): 0 when B <= 0 or the light is behind x.
GRID_FN vec3 lgh_splat_radiance(SplatParams p, uint level, vec3 centre, vec3 normal, vec3 intensity, vec3 x,
                                vec3 n, vec3 albedo) {
    float b = lgh_splat_blend(p, level, centre, x);
    if (!(b > 0.0f)) return vec3(0.0f);
    return vpl_radiance(centre, normal, intensity, x, n, albedo, p.eps2) * b;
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

GRID_SHARED_END
#endif
