// Shadowed LGH light (DESIGN.md §7), shared by the splat's sample selection and the shadow-trace pass on the
// GPU (shaders/splat/, shaders/shadow/) and the CPU mirror (render/cpu/cpu_lgh_shadow.cpp).
//
// Every light fragment of level >= shadow.min_level is a candidate for each of the pixel's k sub-samples m: a
// position jittered inside the cloud of VPLs it stands for (p̄ + s·t⊙πσ, t per axis from the raised cosine on
// [-1, 1]), its blended unshadowed radiance F toward that position and weight f = luminance(F). The winner of
// sub-sample m is the candidate with the smallest key E/f, E exponential (a weighted race: P(i) = f_i / Σf,
// whatever the order the fragments arrive in). Every random number comes from hash(pixel, m, light, frame seed),
// so the shadow pass regenerates the winner's position exactly.
#ifndef GRID_SHARED_LGH_SHADOW_H
#define GRID_SHARED_LGH_SHADOW_H
#include "color.h"
#include "lang.h"
#include "lgh_splat.h"
#include "random.h"

GRID_SHARED_BEGIN

GRID_CONST uint k_shadow_max_samples = 16u;

struct ShadowParams {
    uint samples;      // k
    uint min_level;    // shadow.min_level
    float jitter;      // s
    uint frame_seed;   // per frame (hash of the seed and the frame index)
};

struct ShadowCandidate {
    vec3 position;     // jittered light position
    float weight;      // f = luminance(radiance), 0 when the light takes no part
    vec3 radiance;     // F: blended unshadowed radiance toward `position`
    float race;        // E, exponential with rate 1
};

// t in [-1, 1] with density (1 + cos πt) / 2 from two uniforms: t = u on acceptance, else u - 1.
GRID_FN float raised_cosine(float u, float accept) {
    return accept > 0.5f + 0.5f * cos(k_pi * u) ? u - 1.0f : u;
}

GRID_FN uint shadow_frame_seed(uint seed, uint frame) { return hash2(seed, frame); }

// Candidate of sub-sample m of `pixel` for grid light g (id `light`; its intensity scaled by the caller, e.g.
// interleaving's n²) at the receiver x (normal n, albedo).
GRID_FN ShadowCandidate shadow_candidate(SplatParams sp, ShadowParams shp, uint pixel, uint m, uint light,
                                         GridLight g, vec3 intensity, vec3 x, vec3 n, vec3 albedo) {
    uint level = g.level;
    vec3 centre = g.centre;
    ShadowCandidate c;
    c.position = centre;
    c.weight = 0.0f;
    c.radiance = vec3(0.0f);
    c.race = 1.0f;
    if (level < shp.min_level) return c;
    float b = lgh_splat_blend(sp, level, centre, x);   // the blend weight of the unjittered centre
    if (!(b > 0.0f)) return c;
    RngStream rng = rng_stream(hash4(pixel, m, light, shp.frame_seed));
    float u0 = rng_next(rng);
    float a0 = rng_next(rng);
    float u1 = rng_next(rng);
    float a1 = rng_next(rng);
    float u2 = rng_next(rng);
    float a2 = rng_next(rng);
    float e = rng_next(rng);
    vec3 t = vec3(raised_cosine(u0, a0), raised_cosine(u1, a1), raised_cosine(u2, a2));
    c.position = centre + t * g.spread * (shp.jitter * k_pi);
    c.radiance = lgh_light_radiance(sp.profile, c.position, g.normal, g.normal_abs, intensity, x, n, albedo, sp.eps2) * b;
    c.weight = luminance(c.radiance);
    c.race = exponential_from_unit(e);
    return c;
}

// The race key E/f as float bits (ordered like the floats for f > 0): the high word of the 64-bit slot, the
// light id the low word.
GRID_FN uint shadow_key_bits(ShadowCandidate c) { return floatBitsToUint(c.race / c.weight); }

// How far the shadow ray toward a candidate at distance d goes: it stops short of the cloud of VPLs the light
// stands for (by the length of its spread, at most half the way), so the surfaces the VPLs lie on — or an
// object they surround, where an aggregated centre can fall — do not shadow the light they make up.
GRID_FN float shadow_ray_length(float d, vec3 spread, float ray_epsilon) {
    return max(d - min(0.5f * d, length(spread)) - 2.0f * ray_epsilon, 0.0f);
}

// Per sub-sample: Û = F Σf / f and Ŝ = Û V; 0 for non-finite terms.
GRID_FN vec3 shadow_unshadowed_estimate(ShadowCandidate c, float weight_sum) {
    if (!(c.weight > 0.0f) || !(weight_sum > 0.0f)) return vec3(0.0f);
    vec3 u = c.radiance * (weight_sum / c.weight);
    if (isnan(u.x) || isnan(u.y) || isnan(u.z) || isinf(u.x) || isinf(u.y) || isinf(u.z)) return vec3(0.0f);
    return u;
}

// ---------------------------------------------------------------------------------------------------
// Denoising: an à-trous wavelet (5-tap B3 spline per axis, taps 2^i apart) with edge-stopping weights from the
// receiver's distance to the eye, its normal and the luminance of the unshadowed splat, the same weights for S and
// U; then R = lum(S) / lum(U) (1 where U is tiny).

GRID_FN float atrous_tap(int i) {
    int a = abs(i);
    return a == 0 ? 0.375f : (a == 1 ? 0.25f : 0.0625f);
}

GRID_FN float atrous_weight(float z_p, float z_q, vec3 n_p, vec3 n_q, float l_p, float l_q) {
    float wz = exp(-abs(z_p - z_q) / (0.02f * z_p + 1e-6f));
    float c = max(dot(n_p, n_q), 0.0f);
    float c2 = c * c;
    float c4 = c2 * c2;
    float c8 = c4 * c4;
    float c16 = c8 * c8;
    float wn = c16 * c16;
    float wl = exp(-abs(l_p - l_q) / (0.5f * max(l_p, l_q) + 1e-20f));
    return wz * wn * wl;
}

GRID_FN float shadow_ratio(vec3 s, vec3 u) {
    float lu = luminance(u);
    float ls = luminance(s);
    if (!(lu > 1e-12f)) return 1.0f;
    return clamp(ls / lu, 0.0f, 1.0f);
}

GRID_SHARED_END
#endif
