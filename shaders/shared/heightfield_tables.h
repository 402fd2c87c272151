// Height-field GI math, part 2: the constant tables of heightfield_sh.h, computed once by quadrature in double
// precision (Gauss–Legendre in the polar angle, 200 points, for A; 24 x 48 Gauss–Legendre x uniform-azimuth
// points, exact for these polynomial integrands, for the triple products). tests/unit/heightfield/sh_test.cpp
// recomputes every entry by independent quadrature and checks the list of triple products is complete.
#ifndef GRID_SHARED_HEIGHTFIELD_TABLES_H
#define GRID_SHARED_HEIGHTFIELD_TABLES_H
#include "heightfield_sh.h"

#ifdef __cplusplus
#define HF_TABLE(type, name, count) inline constexpr type name[count] = {
#define HF_TABLE_END };
#else
#define HF_TABLE(type, name, count) const type name[count] = type[count](
#define HF_TABLE_END );
#endif

GRID_SHARED_BEGIN

// A[(l,|m|)][k] = ∫ E_l|m|(s) P̃_k(s) ds, row l(l+1)/2 + |m|, column k (heightfield_sh.h).
HF_TABLE(float, k_hf_nlp_to_sh, 60)
    3.989422804e-01f, 0.000000000e+00f, 0.000000000e+00f, 0.000000000e+00f, 0.000000000e+00f, 0.000000000e+00f,  // (l=0,|m|=0)
    0.000000000e+00f, 3.989422804e-01f, 0.000000000e+00f, 0.000000000e+00f, 0.000000000e+00f, 0.000000000e+00f,  // (l=1,|m|=0)
    -3.837475155e-01f, 0.000000000e+00f, 1.072606914e-01f, 0.000000000e+00f, 1.798816479e-02f, 0.000000000e+00f,  // (l=1,|m|=1)
    0.000000000e+00f, 0.000000000e+00f, 3.989422804e-01f, 0.000000000e+00f, 0.000000000e+00f, 0.000000000e+00f,  // (l=2,|m|=0)
    0.000000000e+00f, -3.715619342e-01f, 0.000000000e+00f, 1.418925574e-01f, 0.000000000e+00f, 2.779245843e-02f,  // (l=2,|m|=1)
    3.641828102e-01f, 0.000000000e+00f, -1.628675040e-01f, 0.000000000e+00f, 0.000000000e+00f, 0.000000000e+00f,  // (l=2,|m|=2)
    0.000000000e+00f, 0.000000000e+00f, 0.000000000e+00f, 3.989422804e-01f, 0.000000000e+00f, 0.000000000e+00f,  // (l=3,|m|=0)
    -8.974073287e-02f, 0.000000000e+00f, -3.511661633e-01f, 0.000000000e+00f, 1.619539789e-01f, 0.000000000e+00f,  // (l=3,|m|=1)
    0.000000000e+00f, 3.337790589e-01f, 0.000000000e+00f, -2.185096861e-01f, 0.000000000e+00f, 0.000000000e+00f,  // (l=3,|m|=2)
    -3.475643639e-01f, 0.000000000e+00f, 1.942943861e-01f, 0.000000000e+00f, -2.443811934e-02f, 0.000000000e+00f  // (l=3,|m|=3)
HF_TABLE_END

// Real SH triple products Γ_ijk = ∫ Y_i Y_j Y_k dω for i < 9 (what a diffuse receiver needs) and j <= k < 16,
// |Γ| > 1e-9: k_hf_gaunt_index packs i | j << 4 | k << 8.
GRID_CONST uint k_hf_gaunt_count = 125u;
HF_TABLE(uint, k_hf_gaunt_index, 125)
    0u, 272u, 544u, 816u, 1088u, 1360u, 1632u, 1904u, 2176u, 2448u, 2720u, 2992u,
    3264u, 3536u, 3808u, 4080u, 257u, 1553u, 2065u, 1313u, 1073u, 3393u, 3905u, 3153u,
    3665u, 2913u, 2673u, 2433u, 2945u, 514u, 1298u, 1570u, 1842u, 2626u, 2898u, 3170u,
    3442u, 3714u, 771u, 1043u, 1827u, 1587u, 2099u, 2371u, 2883u, 2643u, 3427u, 3187u,
    3699u, 3459u, 3971u, 1028u, 788u, 3348u, 3860u, 2596u, 2356u, 2868u, 1604u, 1876u,
    3476u, 3236u, 3508u, 4020u, 1285u, 533u, 3093u, 3605u, 2853u, 2613u, 1861u, 1621u,
    2133u, 3733u, 3493u, 4005u, 3253u, 3765u, 1542u, 278u, 2838u, 550u, 3110u, 822u,
    3382u, 1094u, 1366u, 1638u, 1910u, 2182u, 2454u, 2998u, 3270u, 3542u, 4086u, 1799u,
    2583u, 807u, 3367u, 3127u, 3639u, 1351u, 1895u, 2167u, 2711u, 2983u, 3527u, 3799u,
    4071u, 2056u, 280u, 2328u, 2840u, 3624u, 824u, 3384u, 3896u, 1368u, 2152u, 1912u,
    2968u, 3000u, 3784u, 3544u, 4056u
HF_TABLE_END
HF_TABLE(float, k_hf_gaunt_value, 125)
    2.820947918e-01f, 2.820947918e-01f, 2.820947918e-01f, 2.820947918e-01f, 2.820947918e-01f, 2.820947918e-01f,
    2.820947918e-01f, 2.820947918e-01f, 2.820947918e-01f, 2.820947918e-01f, 2.820947918e-01f, 2.820947918e-01f,
    2.820947918e-01f, 2.820947918e-01f, 2.820947918e-01f, 2.820947918e-01f, 2.820947918e-01f, -1.261566261e-01f,
    -2.185096861e-01f, 2.185096861e-01f, 2.185096861e-01f, -5.839917008e-02f, -2.261790132e-01f, -1.430481681e-01f,
    -1.846743909e-01f, 2.023006594e-01f, 1.846743909e-01f, 2.261790132e-01f, 5.839917008e-02f, 2.820947918e-01f,
    2.185096861e-01f, 2.523132522e-01f, 2.185096861e-01f, 1.846743909e-01f, 2.335966803e-01f, 2.477666951e-01f,
    2.335966803e-01f, 1.846743909e-01f, 2.820947918e-01f, 2.185096861e-01f, 2.185096861e-01f, -1.261566261e-01f,
    2.185096861e-01f, 2.261790132e-01f, -5.839917008e-02f, 1.846743909e-01f, 2.023006594e-01f, -1.430481681e-01f,
    1.846743909e-01f, -5.839917008e-02f, 2.261790132e-01f, 2.820947918e-01f, 2.185096861e-01f, -5.839917008e-02f,
    -2.261790132e-01f, 1.846743909e-01f, 2.261790132e-01f, -5.839917008e-02f, -1.802237516e-01f, 1.560783472e-01f,
    -9.403159726e-02f, -1.880631945e-01f, 1.456731241e-01f, 9.403159726e-02f, 2.820947918e-01f, 2.185096861e-01f,
    -1.430481681e-01f, -1.846743909e-01f, 2.335966803e-01f, 1.846743909e-01f, 1.560783472e-01f, 9.011187579e-02f,
    -1.560783472e-01f, 1.486770097e-01f, 1.151647165e-01f, -1.486770097e-01f, 5.947080387e-02f, -1.151647165e-01f,
    2.820947918e-01f, -1.261566261e-01f, 2.023006594e-01f, 2.523132522e-01f, 2.477666951e-01f, -1.261566261e-01f,
    2.023006594e-01f, -1.802237516e-01f, 9.011187579e-02f, 1.802237516e-01f, 9.011187579e-02f, -1.802237516e-01f,
    -2.102610435e-01f, 1.261566261e-01f, 1.682088348e-01f, 1.261566261e-01f, -2.102610435e-01f, 2.820947918e-01f,
    1.846743909e-01f, 2.185096861e-01f, 2.335966803e-01f, -1.430481681e-01f, 1.846743909e-01f, 1.560783472e-01f,
    9.011187579e-02f, 1.560783472e-01f, 1.486770097e-01f, 1.151647165e-01f, 5.947080387e-02f, 1.151647165e-01f,
    1.486770097e-01f, 2.820947918e-01f, -2.185096861e-01f, 2.261790132e-01f, 5.839917008e-02f, 1.846743909e-01f,
    2.185096861e-01f, -5.839917008e-02f, 2.261790132e-01f, -1.560783472e-01f, -1.802237516e-01f, 1.560783472e-01f,
    -9.403159726e-02f, -1.456731241e-01f, -1.880631945e-01f, 1.456731241e-01f, -9.403159726e-02f
HF_TABLE_END

// SH coefficients (l <= 3) of the tent-blended spherical function whose trig-weighted NLP sums are S.
GRID_FN HfSh hf_nlp_to_sh(HfTrigNlp s) {
    HfSh y;
    HF_UNROLL for (uint l = 0u; l < 4u; ++l) {
        HF_UNROLL for (uint a = 0u; a <= 2u * l; ++a) {
            int m = int(a) - int(l);
            uint row = l * (l + 1u) / 2u + uint(abs(m));
            uint t = uint(m + 3);
            float v = 0.0f;
            HF_UNROLL for (uint k = 0u; k < 6u; ++k) v += k_hf_nlp_to_sh[row * 6u + k] * s.c[t * 6u + k];
            y.c[l * l + a] = v;
        }
    }
    return y;
}

GRID_FN HfShRgb hf_nlp_to_sh_rgb(HfTrigNlpRgb s) {
    HfShRgb y;
    HF_UNROLL for (uint l = 0u; l < 4u; ++l) {
        HF_UNROLL for (uint a = 0u; a <= 2u * l; ++a) {
            int m = int(a) - int(l);
            uint row = l * (l + 1u) / 2u + uint(abs(m));
            uint t = uint(m + 3);
            vec3 v = vec3(0.0f);
            HF_UNROLL for (uint k = 0u; k < 6u; ++k) v += k_hf_nlp_to_sh[row * 6u + k] * s.c[t * 6u + k];
            y.c[l * l + a] = v;
        }
    }
    return y;
}

// The l <= 2 coefficients only (what diffuse shading uses) of hf_nlp_to_sh_rgb.
GRID_FN HfSh9Rgb hf_nlp_to_sh9_rgb(HfTrigNlpRgb s) {
    HfSh9Rgb y;
    HF_UNROLL for (uint l = 0u; l < 3u; ++l) {
        HF_UNROLL for (uint a = 0u; a <= 2u * l; ++a) {
            int m = int(a) - int(l);
            uint row = l * (l + 1u) / 2u + uint(abs(m));
            uint t = uint(m + 3);
            vec3 v = vec3(0.0f);
            HF_UNROLL for (uint k = 0u; k < 6u; ++k) v += k_hf_nlp_to_sh[row * 6u + k] * s.c[t * 6u + k];
            y.c[l * l + a] = v;
        }
    }
    return y;
}

// The SH product (a ⊗ b)_i = Σ_jk Γ_ijk a_j b_k of a monochrome and an RGB function, projected onto the
// first 9 coefficients (l <= 2, all a diffuse receiver's clamped-cosine lobe sees); entries 9..15 are zero.
GRID_FN HfShRgb hf_sh_product_diffuse(HfSh a, HfShRgb b) {
    HfShRgb r = hf_sh_rgb_zero();
    for (uint e = 0u; e < k_hf_gaunt_count; ++e) {
        uint packed = k_hf_gaunt_index[e];
        uint i = packed & 15u;
        uint j = (packed >> 4u) & 15u;
        uint k = (packed >> 8u) & 15u;
        float g = k_hf_gaunt_value[e];
        vec3 v = a.c[j] * b.c[k];
        if (j != k) v += a.c[k] * b.c[j];
        r.c[i] += g * v;
    }
    return r;
}

#ifdef __cplusplus
// The product with a fixed RGB function b as a matrix: (a ⊗ b)_i = Σ_j M[i·16 + j] a_j for i < 9 (host side: the
// environment's product matrix goes into HfParams::sky_matrix, so per pixel the SH product is 144 MACs with
// constant indices).
inline void hf_sh_product_matrix(const HfShRgb& b, vec3 (&m)[144]) {
    for (uint i = 0u; i < 144u; ++i) m[i] = vec3(0.0f);
    for (uint e = 0u; e < k_hf_gaunt_count; ++e) {
        const uint packed = k_hf_gaunt_index[e];
        const uint i = packed & 15u, j = (packed >> 4u) & 15u, k = (packed >> 8u) & 15u;
        const float g = k_hf_gaunt_value[e];
        m[i * 16u + j] += g * b.c[k];
        if (j != k) m[i * 16u + k] += g * b.c[j];
    }
}
#endif

GRID_SHARED_END
#endif
