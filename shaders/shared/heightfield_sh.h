// Height-field GI math, part 1 (issue H1, notes A.4–A.6): real spherical harmonics of order 4 (l <= 3),
// normalized Legendre polynomials (NLP) of elevation, the azimuthal tent factors that blend per-azimuth
// elevation functions into a spherical function, and the NLP->SH operator. The constant tables (the
// NLP->SH matrix and the SH triple-product coefficients) are in heightfield_tables.h.
//
// Frames. A terrain frame is the terrain's local frame in metres (+Y up, grid along x and z). Its SH axes
// are (x, y, z)_sh = (x, z, y)_terrain, so z_sh is "up", the elevation variable is s = sin(elevation) =
// cos(polar angle) = z_sh and the azimuth φ = atan2(z_terrain, x_terrain) is also the direction
// (cos φ, sin φ) in grid (i, j) coordinates. (The axis swap is a reflection; real SH, their products and
// rotations about z_sh are unaffected by it, and every SH vector here lives in these axes.)
//
// Separation. Every real SH basis function factors as Y_lm(s, φ) = E_l|m|(s)·T_m(φ) with
// T_0 = 1, T_m = √2 cos(mφ) (m > 0), T_m = √2 sin(|m|φ) (m < 0), and E_l|m|(s) = Y_l|m|(s, φ = 0) / T_|m|(0).
// An elevation function f(s) along azimuth φ_j is stored as NLP coefficients c_k = ∫ f P̃_k ds, with
// P̃_k = sqrt((2k+1)/2)·P_k, k < k_hf_nlp_count. The spherical function F(s, φ) = Σ_j w_j(φ) f_j(s) with tent
// weights w_j(φ) = max(0, 1 - |φ - φ_j|/Δ) then has SH coefficients
//     y_lm = Σ_k A[(l,|m|)][k] · S_m,k,    S_m,k = Σ_j Z_m(φ_j) c_j,k,    Z_m(φ_j) = Δ·sinc²(|m|Δ/2)·T_m(φ_j),
// A[(l,|m|)][k] = ∫_{-1}^{1} E_l|m|(s) P̃_k(s) ds (one precomputed 10 x 6 matrix).
#ifndef GRID_SHARED_HEIGHTFIELD_SH_H
#define GRID_SHARED_HEIGHTFIELD_SH_H
#include "lang.h"

#ifdef __cplusplus
#define HF_UNROLL
#else
#define HF_UNROLL [[unroll]]
#endif

GRID_SHARED_BEGIN

GRID_CONST uint k_hf_sh_count = 16u;       // SH order 4: l = 0..3
GRID_CONST uint k_hf_sh_diffuse = 9u;      // l <= 2: what a diffuse (clamped-cosine) receiver sees (Â_3 = 0)
GRID_CONST uint k_hf_nlp_count = 6u;       // NLP coefficients per elevation function
GRID_CONST uint k_hf_trig_count = 7u;      // azimuthal frequencies m = -3..3
GRID_CONST uint k_hf_trig_nlp_count = 42u; // k_hf_trig_count * k_hf_nlp_count

struct HfSh {
    float c[16];
};
struct HfShRgb {
    vec3 c[16];
};
// The l <= 2 part of an RGB SH vector: all a diffuse receiver's clamped-cosine lobe sees.
struct HfSh9Rgb {
    vec3 c[9];
};
struct HfNlp {
    float c[6];
};
struct HfNlpRgb {
    vec3 c[6];
};
// Z_m(φ_j) for m = -3..3 (index m + 3).
struct HfTrig {
    float z[7];
};
// S_m,k, index (m + 3) * k_hf_nlp_count + k.
struct HfTrigNlp {
    float c[42];
};
struct HfTrigNlpRgb {
    vec3 c[42];
};

// Terrain-frame direction -> SH axes.
GRID_FN vec3 hf_sh_axes(vec3 d) { return vec3(d.x, d.z, d.y); }
// SH axes -> terrain-frame direction.
GRID_FN vec3 hf_terrain_axes(vec3 w) { return vec3(w.x, w.z, w.y); }

GRID_FN HfSh hf_sh_zero() {
    HfSh r;
    HF_UNROLL for (uint i = 0u; i < 16u; ++i) r.c[i] = 0.0f;
    return r;
}

GRID_FN HfShRgb hf_sh_rgb_zero() {
    HfShRgb r;
    HF_UNROLL for (uint i = 0u; i < 16u; ++i) r.c[i] = vec3(0.0f);
    return r;
}

// The 16 real SH basis functions at unit direction w (SH axes), index l(l+1) + m, with the Condon–Shortley
// phase (the usual graphics table).
GRID_FN HfSh hf_sh_eval(vec3 w) {
    float x = w.x;
    float y = w.y;
    float z = w.z;
    HfSh r;
    r.c[0] = 0.282094792f;
    r.c[1] = -0.488602512f * y;
    r.c[2] = 0.488602512f * z;
    r.c[3] = -0.488602512f * x;
    r.c[4] = 1.092548431f * x * y;
    r.c[5] = -1.092548431f * y * z;
    r.c[6] = 0.315391565f * (3.0f * z * z - 1.0f);
    r.c[7] = -1.092548431f * x * z;
    r.c[8] = 0.546274215f * (x * x - y * y);
    r.c[9] = -0.590043589f * y * (3.0f * x * x - y * y);
    r.c[10] = 2.890611442f * x * y * z;
    r.c[11] = -0.457045799f * y * (5.0f * z * z - 1.0f);
    r.c[12] = 0.373176333f * z * (5.0f * z * z - 3.0f);
    r.c[13] = -0.457045799f * x * (5.0f * z * z - 1.0f);
    r.c[14] = 1.445305721f * z * (x * x - y * y);
    r.c[15] = -0.590043589f * x * (x * x - 3.0f * y * y);
    return r;
}

// Clamped-cosine lobe about unit normal n (SH axes) times Â_l (Ramamoorthi & Hanrahan: π, 2π/3, π/4, 0):
// E(n) = Σ_i lobe_i · L_i is the irradiance from radiance L (SH). Entries 9..15 are zero (Â_3 = 0).
GRID_FN HfSh hf_sh_diffuse_lobe(vec3 n) {
    HfSh y = hf_sh_eval(n);
    HfSh r;
    r.c[0] = 3.14159265f * y.c[0];
    HF_UNROLL for (uint i = 1u; i < 4u; ++i) r.c[i] = 2.09439510f * y.c[i];
    HF_UNROLL for (uint i = 4u; i < 9u; ++i) r.c[i] = 0.785398163f * y.c[i];
    HF_UNROLL for (uint i = 9u; i < 16u; ++i) r.c[i] = 0.0f;
    return r;
}

// Irradiance at normal n from a (monochrome / RGB) radiance SH vector.
GRID_FN float hf_sh_irradiance(HfSh lobe, HfSh l) {
    float e = 0.0f;
    HF_UNROLL for (uint i = 0u; i < 9u; ++i) e += lobe.c[i] * l.c[i];
    return e;
}
GRID_FN vec3 hf_sh_irradiance_rgb(HfSh lobe, HfShRgb l) {
    vec3 e = vec3(0.0f);
    HF_UNROLL for (uint i = 0u; i < 9u; ++i) e += lobe.c[i] * l.c[i];
    return e;
}

GRID_FN vec3 hf_sh9_irradiance_rgb(HfSh lobe, HfSh9Rgb l) {
    vec3 e = vec3(0.0f);
    HF_UNROLL for (uint i = 0u; i < 9u; ++i) e += lobe.c[i] * l.c[i];
    return e;
}

// Legendre polynomials P_0..P_6 at s (three-term recurrence), returned in c[0..5] = P_0..P_5 and *p6.
GRID_FN HfNlp hf_legendre(float s, GRID_OUT(float) p6) {
    float p[7];
    p[0] = 1.0f;
    p[1] = s;
    HF_UNROLL for (uint k = 1u; k < 6u; ++k) {
        float fk = float(k);
        p[k + 1u] = ((2.0f * fk + 1.0f) * s * p[k] - fk * p[k - 1u]) / (fk + 1.0f);
    }
    HfNlp r;
    HF_UNROLL for (uint k = 0u; k < 6u; ++k) r.c[k] = p[k];
    p6 = p[6];
    return r;
}

// The NLP basis P̃_k(s), k = 0..5.
GRID_FN HfNlp hf_nlp_basis(float s) {
    float p6;
    HfNlp p = hf_legendre(s, p6);
    HfNlp r;
    r.c[0] = 0.707106781f * p.c[0];
    r.c[1] = 1.224744871f * p.c[1];
    r.c[2] = 1.581138830f * p.c[2];
    r.c[3] = 1.870828693f * p.c[3];
    r.c[4] = 2.121320344f * p.c[4];
    r.c[5] = 2.345207880f * p.c[5];
    return r;
}

// Antiderivatives of the NLP basis: G_k(s) with ∫_a^b P̃_k ds = G_k(b) - G_k(a).
// G_0 = s/√2; G_k = (P_{k+1} - P_{k-1}) / sqrt(2(2k+1)) for k >= 1 (zero at s = ±1).
GRID_FN HfNlp hf_nlp_antiderivative(float s) {
    float p6;
    HfNlp p = hf_legendre(s, p6);
    HfNlp r;
    r.c[0] = 0.707106781f * s;
    r.c[1] = (p.c[2] - p.c[0]) * 0.408248290f;
    r.c[2] = (p.c[3] - p.c[1]) * 0.316227766f;
    r.c[3] = (p.c[4] - p.c[2]) * 0.267261242f;
    r.c[4] = (p.c[5] - p.c[3]) * 0.235702260f;
    r.c[5] = (p6 - p.c[4]) * 0.213200716f;
    return r;
}

// f(s) = Σ_k c_k P̃_k(s).
GRID_FN float hf_nlp_eval(HfNlp c, float s) {
    HfNlp b = hf_nlp_basis(s);
    float v = 0.0f;
    HF_UNROLL for (uint k = 0u; k < 6u; ++k) v += c.c[k] * b.c[k];
    return v;
}

// NLP coefficients of the step function that is 1 on (s0, 1] and 0 below: the visibility of an azimuth
// whose horizon has sine s0. `g0` = hf_nlp_antiderivative(s0).
GRID_FN HfNlp hf_nlp_visible_above(HfNlp g0) {
    HfNlp r;
    r.c[0] = 0.707106781f - g0.c[0];
    HF_UNROLL for (uint k = 1u; k < 6u; ++k) r.c[k] = -g0.c[k];
    return r;
}

GRID_FN float hf_sinc2(float x) {
    if (abs(x) < 1e-4f) return 1.0f - x * x / 3.0f;
    float s = sin(x) / x;
    return s * s;
}

// Δ·sinc²(|m|Δ/2)·√2 for m = 1..3, and Δ: the azimuth-independent part of the tent factors.
struct HfTentScale {
    float k1;
    float k2;
    float k3;
    float delta;
};

GRID_FN HfTentScale hf_tent_scale(float delta) {
    HfTentScale t;
    t.k1 = 1.414213562f * delta * hf_sinc2(0.5f * delta);
    t.k2 = 1.414213562f * delta * hf_sinc2(delta);
    t.k3 = 1.414213562f * delta * hf_sinc2(1.5f * delta);
    t.delta = delta;
    return t;
}

// Z_m(φ) = Δ·sinc²(|m|Δ/2)·T_m(φ) for m = -3..3 from cos φ, sin φ: the Fourier coefficient of the tent of
// half-width Δ centred at φ against T_m.
GRID_FN HfTrig hf_tent_factors_cs(float c1, float s1, HfTentScale k) {
    float c2 = c1 * c1 - s1 * s1;
    float s2 = 2.0f * s1 * c1;
    float c3 = c2 * c1 - s2 * s1;
    float s3 = s2 * c1 + c2 * s1;
    HfTrig t;
    t.z[0] = k.k3 * s3;
    t.z[1] = k.k2 * s2;
    t.z[2] = k.k1 * s1;
    t.z[3] = k.delta;
    t.z[4] = k.k1 * c1;
    t.z[5] = k.k2 * c2;
    t.z[6] = k.k3 * c3;
    return t;
}

GRID_FN HfTrig hf_tent_factors(float phi, float delta) {
    return hf_tent_factors_cs(cos(phi), sin(phi), hf_tent_scale(delta));
}

GRID_FN HfTrigNlp hf_trig_nlp_zero() {
    HfTrigNlp r;
    HF_UNROLL for (uint i = 0u; i < 42u; ++i) r.c[i] = 0.0f;
    return r;
}

GRID_FN HfTrigNlpRgb hf_trig_nlp_rgb_zero() {
    HfTrigNlpRgb r;
    HF_UNROLL for (uint i = 0u; i < 42u; ++i) r.c[i] = vec3(0.0f);
    return r;
}

// S += Z(φ_j) ⊗ c_j.
GRID_FN void hf_trig_accumulate(GRID_INOUT(HfTrigNlp) acc, HfTrig z, HfNlp c) {
    HF_UNROLL for (uint m = 0u; m < 7u; ++m) {
        HF_UNROLL for (uint k = 0u; k < 6u; ++k) acc.c[m * 6u + k] += z.z[m] * c.c[k];
    }
}

GRID_FN void hf_trig_accumulate_rgb(GRID_INOUT(HfTrigNlpRgb) acc, HfTrig z, HfNlpRgb c) {
    HF_UNROLL for (uint m = 0u; m < 7u; ++m) {
        HF_UNROLL for (uint k = 0u; k < 6u; ++k) acc.c[m * 6u + k] += z.z[m] * c.c[k];
    }
}

GRID_SHARED_END
#endif
