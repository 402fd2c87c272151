// Height-field GI math, part 3 (issue H1, notes A.2–A.3): the terrain's parameter block, pyramid addressing,
// the multi-resolution sampling schedule along an azimuth, blocking angles, the running-maximum horizon and the
// casting set. The GPU passes (shaders/heightfield/*.comp) and the CPU mirror (render/cpu/heightfield_cpu.cpp)
// both run their marching loops over exactly these functions.
//
// Grid. Height sample (i, j) of a W x D field sits at terrain-frame position (i·cell, h_ij, j·cell) (metres,
// heights already scaled); "texel units" measure horizontal distance in grid steps. Pyramid level ℓ has
// ceil(W/2^ℓ) x ceil(D/2^ℓ) entries, entry (a, b) the average of level ℓ-1's entries (2a..2a+1, 2b..2b+1)
// (clamped at odd edges); its centre lies at texel position 2^ℓ·a + (2^ℓ - 1)/2. All levels of one pyramid are
// packed in one array (level_offset).
//
// Sampling along azimuth φ from receiver p: sample i at distance τ_i = 2^(i/s) texels (s = samples per
// level), read from level ℓ_i = max(0, (i - b_s) / s) (integer division), where b_s = ceil(s·log2(1/(2^(1/s)-1)))
// makes the level's texel size match the spacing of successive samples there (s = 1: ℓ_i = i, one sample per
// level as in SN08; s = 2: b = 3; s = 4: b = 10). Samples outside the grid end the march (the terrain ends).
#ifndef GRID_SHARED_HEIGHTFIELD_H
#define GRID_SHARED_HEIGHTFIELD_H
#include "heightfield_sh.h"
#include "lang.h"

GRID_SHARED_BEGIN

GRID_CONST uint k_hf_max_levels = 16u;       // pyramids up to 32768 samples a side
GRID_CONST uint k_hf_max_azimuths = 64u;
GRID_CONST uint k_hf_max_samples_per_level = 4u;
// Per-invocation loop budget (llvmpipe ends a shader's loops after 65,535 iterations): azimuths x samples.
GRID_CONST uint k_hf_max_march_steps = 8192u;
// Area-light samples the bounce source takes per light (a fixed 2 x 2 stratification at cell centres).
GRID_CONST uint k_hf_area_samples = 4u;

// One terrain's constants (a storage buffer, scalar layout; render/passes/heightfield.cpp fills it).
struct HfParams {
    mat4 frame;              // terrain frame (metres) -> world
    mat4 inv_frame;          // world -> terrain frame
    vec3 env_sh[16];         // environment radiance, SH in the terrain's SH axes (heightfield_sh.h)
    vec3 sky_matrix[144];    // the SH product with env_sh as a matrix (hf_sh_product_matrix), rows i < 9
    uint width;              // height samples along x
    uint depth;              // along z
    uint levels;             // pyramid levels (level 0 = the samples; the last is 1 x 1)
    uint azimuths;           // m, full swath
    uint rec_w;              // receivers along x (ceil(width / subsample))
    uint rec_d;
    uint subsample;          // receiver spacing in samples (1 or 2)
    uint samples_per_level;  // s
    float cell;              // metres between neighbouring samples
    float phi0;              // azimuth of direction 0, radians
    uint instance_id;        // the terrain's G-buffer id (instance + 1)
    uint material;           // index into the scene's materials
    uint level_bias;         // b_s
    uint max_samples;        // march length bound per azimuth
    uint light_count;        // analytic lights in the bounce source
    uint key_azimuths;       // restricted swath for the key light (0 = off; 3 in the talk)
    vec3 key_dir;            // unit terrain-frame direction toward the key light (the first directional light)
    float key_delta;         // spacing of the key swath's azimuths, radians
    vec3 key_matrix[144];    // the SH product with the key light (a delta of its irradiance) as a matrix
    uint level_offset[16];
    uint level_w[16];
    uint level_d[16];
};

GRID_FN uint hf_level_size(uint n, uint level) { return ((n - 1u) >> level) + 1u; }

// One pyramid entry from the four below it.
GRID_FN float hf_box4(float a, float b, float c, float d) { return 0.25f * ((a + b) + (c + d)); }

// b_s for s samples per level (see the header comment).
GRID_FN uint hf_level_bias(uint samples_per_level) {
    if (samples_per_level <= 1u) return 0u;
    if (samples_per_level == 2u) return 3u;
    if (samples_per_level == 3u) return 6u;
    return 10u;
}

GRID_FN float hf_sample_distance(uint i, uint samples_per_level) {
    return exp2(float(i) / float(samples_per_level));
}

// 2^(1/s): the marches step τ_{i+1} = τ_i · ratio from τ_0 = 1 (exact constants, so the GPU and the CPU
// multiply the same floats; within 1e-6 of hf_sample_distance).
GRID_FN float hf_sample_ratio(uint samples_per_level) {
    if (samples_per_level <= 1u) return 2.0f;
    if (samples_per_level == 2u) return 1.414213562f;
    if (samples_per_level == 3u) return 1.259921050f;
    return 1.189207115f;
}

GRID_FN uint hf_sample_level(uint i, uint samples_per_level, uint level_bias, uint levels) {
    uint l = i < level_bias ? 0u : (i - level_bias) / samples_per_level;
    return min(l, levels - 1u);
}

// Samples an azimuth march takes at most on a grid whose larger side has n samples (τ up to the diagonal).
GRID_FN uint hf_max_samples(uint n, uint samples_per_level) {
    float diag = 1.415f * float(n);
    return uint(ceil(log2(max(diag, 1.0f)) * float(samples_per_level))) + 1u;
}

// Bilinear taps of pyramid level `level` at texel position p (level-0 units), clamped to the level.
struct HfTap {
    uint i00;
    uint i10;
    uint i01;
    uint i11;
    vec4 w;
};

GRID_FN HfTap hf_tap(vec2 p, uint level, uint lw, uint ld, uint offset) {
    float inv = 1.0f / float(1u << level);
    float qx = clamp((p.x + 0.5f) * inv - 0.5f, 0.0f, float(lw - 1u));
    float qy = clamp((p.y + 0.5f) * inv - 0.5f, 0.0f, float(ld - 1u));
    float x0f = floor(qx);
    float y0f = floor(qy);
    float tx = qx - x0f;
    float ty = qy - y0f;
    uint x0 = uint(x0f);
    uint y0 = uint(y0f);
    uint x1 = min(x0 + 1u, lw - 1u);
    uint y1 = min(y0 + 1u, ld - 1u);
    HfTap t;
    t.i00 = offset + y0 * lw + x0;
    t.i10 = offset + y0 * lw + x1;
    t.i01 = offset + y1 * lw + x0;
    t.i11 = offset + y1 * lw + x1;
    t.w = vec4((1.0f - tx) * (1.0f - ty), tx * (1.0f - ty), (1.0f - tx) * ty, tx * ty);
    return t;
}

// Whether texel position p lies on the grid.
GRID_FN bool hf_inside(vec2 p, uint width, uint depth) {
    return p.x >= 0.0f && p.y >= 0.0f && p.x <= float(width - 1u) && p.y <= float(depth - 1u);
}

// Sine of the blocking angle of a sample dh metres above the receiver at horizontal distance d metres.
GRID_FN float hf_blocking_sin(float dh, float d) { return dh * inversesqrt(dh * dh + d * d); }

// Unit azimuth direction j of m (grid coordinates = terrain x, z).
GRID_FN float hf_azimuth(uint j, uint m, float phi0) { return phi0 + k_two_pi * (float(j) / float(m)); }

// The casting-set state along one azimuth: running maximum of the blocking sine, the NLP antiderivative at
// it, and the indirect radiance projected so far (band (previous maximum, new maximum] per member).
struct HfCast {
    float s_max;
    HfNlp g_max;
    HfNlpRgb c;
};

GRID_FN HfCast hf_cast_begin() {
    HfCast st;
    st.s_max = -1.0f;
    st.g_max = hf_nlp_antiderivative(-1.0f);
    HF_UNROLL for (uint k = 0u; k < 6u; ++k) st.c.c[k] = vec3(0.0f);
    return st;
}

// One sample with blocking sine s and exitant radiance u toward the receiver: a casting-set member iff it
// rises above everything nearer (s > running maximum); it then fills the elevation band it uncovers.
GRID_FN void hf_cast_step(GRID_INOUT(HfCast) st, float s, vec3 u) {
    if (s > st.s_max) {
        HfNlp g = hf_nlp_antiderivative(s);
        HF_UNROLL for (uint k = 0u; k < 6u; ++k) st.c.c[k] += u * (g.c[k] - st.g_max.c[k]);
        st.g_max = g;
        st.s_max = s;
    }
}

// Visibility of the azimuth (1 above the horizon) in NLP.
GRID_FN HfNlp hf_cast_visibility(HfCast st) { return hf_nlp_visible_above(st.g_max); }

// Terrain-frame normal at a sample from its neighbours' heights: hl/hr at -x/+x, hd/hu at -z/+z, span_x/span_z
// the horizontal distances between those neighbours (metres; one-sided at the edges).
GRID_FN vec3 hf_normal(float hl, float hr, float hd, float hu, float span_x, float span_z) {
    return normalize(vec3(-(hr - hl) / span_x, 1.0f, -(hu - hd) / span_z));
}

// Texture coordinates of sample (i, j) (the terrain mesh's uvs).
GRID_FN vec2 hf_sample_uv(uint i, uint j, uint width, uint depth) {
    return vec2(float(i) / float(max(width, 2u) - 1u), float(j) / float(max(depth, 2u) - 1u));
}

// Bilinear weights and receiver indices for texel position g (level-0 units) on the receiver grid.
GRID_FN HfTap hf_receiver_tap(vec2 g, uint subsample, uint rec_w, uint rec_d) {
    vec2 r = g / float(subsample);
    float qx = clamp(r.x, 0.0f, float(rec_w - 1u));
    float qy = clamp(r.y, 0.0f, float(rec_d - 1u));
    float x0f = floor(qx);
    float y0f = floor(qy);
    float tx = qx - x0f;
    float ty = qy - y0f;
    uint x0 = uint(x0f);
    uint y0 = uint(y0f);
    uint x1 = min(x0 + 1u, rec_w - 1u);
    uint y1 = min(y0 + 1u, rec_d - 1u);
    HfTap t;
    t.i00 = y0 * rec_w + x0;
    t.i10 = y0 * rec_w + x1;
    t.i01 = y1 * rec_w + x0;
    t.i11 = y1 * rec_w + x1;
    t.w = vec4((1.0f - tx) * (1.0f - ty), tx * (1.0f - ty), (1.0f - tx) * ty, tx * ty);
    return t;
}

GRID_SHARED_END
#endif
