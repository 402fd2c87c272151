// The deterministic build's raw sums: int64 fixed point (value x 2^exp, truncated), so sums are exact integer
// additions whose result does not depend on the order of the VPLs or of the threads, the GPU and the CPU
// mirror produce the same bits, and a dynamic update can subtract exactly what a build added.
// Exponents (LghHeader::flux_exp for flux- and luminance-weighted sums, weight_exp for sum w and sum w d) keep
// every per-vertex sum below 2^60 (lgh_flux_exponent), and re-centring below 2^62.
// GLSL: the including shader enables GL_EXT_shader_explicit_arithmetic_types_int64.
#ifndef GRID_SHARED_LGH_FIXED_H
#define GRID_SHARED_LGH_FIXED_H
#include "lgh.h"
#ifdef __cplusplus
#include <glm/gtc/type_precision.hpp>
#endif

GRID_SHARED_BEGIN

struct LghFixed {
    i64vec4 s0, s1, s2, s3, s4;   // the LghSums fields, scaled
};

GRID_FN int64_t lgh_q(float x, int e) { return int64_t(ldexp(x, e)); }
GRID_FN float lgh_dq(int64_t x, int e) { return ldexp(float(x), -e); }

GRID_FN LghFixed lgh_fixed_zero() {
    LghFixed f;
    f.s0 = i64vec4(0);
    f.s1 = i64vec4(0);
    f.s2 = i64vec4(0);
    f.s3 = i64vec4(0);
    f.s4 = i64vec4(0);
    return f;
}

// fe scales flux-like values, we the weight and sum w d.
GRID_FN LghFixed lgh_quantize(LghSums c, int fe, int we) {
    LghFixed f;
    f.s0 = i64vec4(lgh_q(c.s0.x, fe), lgh_q(c.s0.y, fe), lgh_q(c.s0.z, fe), lgh_q(c.s0.w, we));
    f.s1 = i64vec4(lgh_q(c.s1.x, fe), lgh_q(c.s1.y, fe), lgh_q(c.s1.z, fe), lgh_q(c.s1.w, fe));
    f.s2 = i64vec4(lgh_q(c.s2.x, fe), lgh_q(c.s2.y, fe), lgh_q(c.s2.z, fe), lgh_q(c.s2.w, fe));
    f.s3 = i64vec4(lgh_q(c.s3.x, fe), lgh_q(c.s3.y, fe), lgh_q(c.s3.z, fe), lgh_q(c.s3.w, fe));
    f.s4 = i64vec4(lgh_q(c.s4.x, we), lgh_q(c.s4.y, we), lgh_q(c.s4.z, we), lgh_q(c.s4.w, fe));
    return f;
}

GRID_FN LghSums lgh_dequantize(LghFixed f, int fe, int we) {
    LghSums s;
    s.s0 = vec4(lgh_dq(f.s0.x, fe), lgh_dq(f.s0.y, fe), lgh_dq(f.s0.z, fe), lgh_dq(f.s0.w, we));
    s.s1 = vec4(lgh_dq(f.s1.x, fe), lgh_dq(f.s1.y, fe), lgh_dq(f.s1.z, fe), lgh_dq(f.s1.w, fe));
    s.s2 = vec4(lgh_dq(f.s2.x, fe), lgh_dq(f.s2.y, fe), lgh_dq(f.s2.z, fe), lgh_dq(f.s2.w, fe));
    s.s3 = vec4(lgh_dq(f.s3.x, fe), lgh_dq(f.s3.y, fe), lgh_dq(f.s3.z, fe), lgh_dq(f.s3.w, fe));
    s.s4 = vec4(lgh_dq(f.s4.x, we), lgh_dq(f.s4.y, we), lgh_dq(f.s4.z, we), lgh_dq(f.s4.w, fe));
    return s;
}

GRID_FN void lgh_fixed_add(GRID_INOUT(LghFixed) a, LghFixed b) {
    a.s0 = a.s0 + b.s0;
    a.s1 = a.s1 + b.s1;
    a.s2 = a.s2 + b.s2;
    a.s3 = a.s3 + b.s3;
    a.s4 = a.s4 + b.s4;
}

// -f: a dynamic update subtracts a removed VPL's quantized contribution exactly (render/cpu/lgh_update.h).
GRID_FN LghFixed lgh_fixed_negate(LghFixed f) {
    LghFixed r;
    r.s0 = -f.s0;
    r.s1 = -f.s1;
    r.s2 = -f.s2;
    r.s3 = -f.s3;
    r.s4 = -f.s4;
    return r;
}

// Arithmetic shifts (floor division by 2^n), per component.
GRID_FN int64_t lgh_shr(int64_t x, int n) { return x >> n; }

// lgh_restrict (lgh.h) in fixed point: the restriction weight 2^-nz and the re-centring halvings are shifts.
GRID_FN LghFixed lgh_fixed_restrict(LghFixed f, ivec3 k) {
    int nz = (k.x != 0 ? 1 : 0) + (k.y != 0 ? 1 : 0) + (k.z != 0 ? 1 : 0);
    int64_t kx = int64_t(k.x);
    int64_t ky = int64_t(k.y);
    int64_t kz = int64_t(k.z);
    int64_t sl = f.s1.w;
    int64_t sw = f.s0.w;
    LghFixed r;
    r.s0 = i64vec4(lgh_shr(f.s0.x, nz), lgh_shr(f.s0.y, nz), lgh_shr(f.s0.z, nz), lgh_shr(f.s0.w, nz));
    r.s1 = i64vec4(lgh_shr(f.s1.x + kx * sl, nz + 1), lgh_shr(f.s1.y + ky * sl, nz + 1),
                   lgh_shr(f.s1.z + kz * sl, nz + 1), lgh_shr(sl, nz));
    r.s2 = i64vec4(lgh_shr(f.s2.x + int64_t(2) * kx * f.s1.x + kx * kx * sl, nz + 2),
                   lgh_shr(f.s2.y + int64_t(2) * ky * f.s1.y + ky * ky * sl, nz + 2),
                   lgh_shr(f.s2.z + int64_t(2) * kz * f.s1.z + kz * kz * sl, nz + 2), lgh_shr(f.s2.w, nz));
    r.s3 = i64vec4(lgh_shr(f.s3.x, nz), lgh_shr(f.s3.y, nz), lgh_shr(f.s3.z, nz), lgh_shr(f.s3.w, nz));
    r.s4 = i64vec4(lgh_shr(f.s4.x + kx * sw, nz + 1), lgh_shr(f.s4.y + ky * sw, nz + 1),
                   lgh_shr(f.s4.z + kz * sw, nz + 1), lgh_shr(f.s4.w, nz));
    return r;
}

GRID_FN bool lgh_fixed_emit(LghFixed f) {
    return f.s0.w > int64_t(0) && (f.s0.x > int64_t(0) || f.s0.y > int64_t(0) || f.s0.z > int64_t(0));
}

GRID_SHARED_END
#endif
