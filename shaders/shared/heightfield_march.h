// Height-field GI math, part 4: the per-receiver and per-texel algorithms of the passes, written once for the
// GPU shaders and the CPU mirror. They read the terrain's constants and its pyramids and SH buffers through
// HF_* accessors (no HfParams is copied into a function: on llvmpipe a by-value copy of the ~2.5 KB block per
// call, with dynamically indexed arrays inside, dominated the cost):
// - GLSL: the including shader declares `params` (an HfParams in a storage buffer) and the buffers it needs
//   under the names below, and defines the matching HF_USE_* macros before including this header (functions
//   needing an undeclared buffer are left out);
// - C++: the accessors read an HfData of host arrays passed as the last argument.
//   HF_USE_HEIGHTS   float hf_heights[]     height pyramid (metres)
//   HF_USE_RADIANCE  vec4 hf_radiance[]     radiance pyramid of the previous bounce (rgb exitant radiance)
//   HF_USE_SKY       vec3 hf_sky[]          per receiver: visibility ⊗ environment, SH l <= 2 (9 RGB)
//   HF_USE_INDIRECT  vec3 hf_indirect[]     per receiver: indirect incident radiance, SH l <= 2 (9 RGB)
// (the receivers' order-4 visibility is formed in registers and multiplied with the environment there: a
// diffuse receiver needs only the l <= 2 part of the product, and the product is what the shading reads.)
//   HF_USE_LIGHTS    GpuLight lights[]      the scene's analytic lights
//   HF_USE_KEY       vec3 hf_key[]          per receiver: key-light swath visibility ⊗ key light (9 RGB)
#ifndef GRID_SHARED_HEIGHTFIELD_MARCH_H
#define GRID_SHARED_HEIGHTFIELD_MARCH_H
#include "heightfield.h"
#include "heightfield_tables.h"
#include "lights.h"
#include "scene_types.h"
#include "surface.h"

#ifdef __cplusplus
#define HF_USE_HEIGHTS 1
#define HF_USE_RADIANCE 1
#define HF_USE_SKY 1
#define HF_USE_INDIRECT 1
#define HF_USE_LIGHTS 1
#define HF_USE_KEY 1
#define HF_DATA_PARAM , const HfData& hf_data
#define HF_DATA_ARG , hf_data
#define HF_P (*hf_data.params)
#define HF_HEIGHT(i) hf_data.heights[i]
#define HF_RADIANCE(i) hf_data.radiance[i]
#define HF_SKY(i) hf_data.sky[i]
#define HF_INDIRECT(i) hf_data.indirect[i]
#define HF_LIGHT(i) hf_data.lights[i]
#define HF_KEY(i) hf_data.key[i]
#else
#define HF_DATA_PARAM
#define HF_DATA_ARG
#define HF_P params
#define HF_HEIGHT(i) hf_heights[i]
#define HF_RADIANCE(i) hf_radiance[i]
#define HF_SKY(i) hf_sky[i]
#define HF_INDIRECT(i) hf_indirect[i]
#define HF_LIGHT(i) lights[i]
#define HF_KEY(i) hf_key[i]
#endif

GRID_SHARED_BEGIN

#ifdef __cplusplus
struct HfData {
    const HfParams* params = nullptr;
    const float* heights = nullptr;
    const vec4* radiance = nullptr;
    const vec3* sky = nullptr;
    const vec3* indirect = nullptr;
    const GpuLight* lights = nullptr;
    const vec3* key = nullptr;
};
#endif

// Texel position of receiver (rx, ry).
GRID_FN vec2 hf_receiver_position(uint rx, uint ry HF_DATA_PARAM) {
    return vec2(float(min(rx * HF_P.subsample, HF_P.width - 1u)), float(min(ry * HF_P.subsample, HF_P.depth - 1u)));
}

#ifdef HF_USE_HEIGHTS
GRID_FN float hf_height_at(vec2 p, uint level HF_DATA_PARAM) {
    HfTap t = hf_tap(p, level, HF_P.level_w[level], HF_P.level_d[level], HF_P.level_offset[level]);
    return t.w.x * HF_HEIGHT(t.i00) + t.w.y * HF_HEIGHT(t.i10) + t.w.z * HF_HEIGHT(t.i01) + t.w.w * HF_HEIGHT(t.i11);
}

GRID_FN float hf_height_sample(uint i, uint j HF_DATA_PARAM) { return HF_HEIGHT(j * HF_P.width + i); }

// Terrain-frame normal of sample (i, j) (central differences, one-sided at the edges): the terrain mesh's
// vertex normal.
GRID_FN vec3 hf_sample_normal(uint i, uint j HF_DATA_PARAM) {
    uint il = i > 0u ? i - 1u : i;
    uint ir = min(i + 1u, HF_P.width - 1u);
    uint jd = j > 0u ? j - 1u : j;
    uint ju = min(j + 1u, HF_P.depth - 1u);
    float sx = float(max(ir - il, 1u)) * HF_P.cell;
    float sz = float(max(ju - jd, 1u)) * HF_P.cell;
    return hf_normal(hf_height_sample(il, j HF_DATA_ARG), hf_height_sample(ir, j HF_DATA_ARG),
                     hf_height_sample(i, jd HF_DATA_ARG), hf_height_sample(i, ju HF_DATA_ARG), sx, sz);
}

// Sine of the horizon along unit grid direction `dir` from texel position p0 at height h0: the running maximum
// of the blocking sines of the multi-resolution samples (-1 when no sample lies on the grid).
GRID_FN float hf_horizon_sin(vec2 p0, float h0, vec2 dir HF_DATA_PARAM) {
    float s_max = -1.0f;
    uint spl = HF_P.samples_per_level;
    float ratio = hf_sample_ratio(spl);
    float tau = 1.0f;
    for (uint i = 0u; i < HF_P.max_samples; ++i) {
        vec2 p = p0 + tau * dir;
        if (!hf_inside(p, HF_P.width, HF_P.depth)) break;
        uint level = hf_sample_level(i, spl, HF_P.level_bias, HF_P.levels);
        s_max = max(s_max, hf_blocking_sin(hf_height_at(p, level HF_DATA_ARG) - h0, tau * HF_P.cell));
        tau *= ratio;
    }
    return s_max;
}

// Visibility SH of one receiver: for each of the m azimuths the horizon (hf_horizon_sin); above it the sky is
// visible (NLP step function), and the tent-blended azimuths are projected into SH.
GRID_FN HfSh hf_receiver_visibility(uint rx, uint ry HF_DATA_PARAM) {
    vec2 p0 = hf_receiver_position(rx, ry HF_DATA_ARG);
    float h0 = hf_height_sample(uint(p0.x), uint(p0.y) HF_DATA_ARG);
    uint m = HF_P.azimuths;
    HfTentScale k = hf_tent_scale(k_two_pi / float(m));
    HfTrigNlp acc = hf_trig_nlp_zero();
    for (uint j = 0u; j < m; ++j) {
        float phi = hf_azimuth(j, m, HF_P.phi0);
        float c = cos(phi);
        float s = sin(phi);
        float s_max = hf_horizon_sin(p0, h0, vec2(c, s) HF_DATA_ARG);
        hf_trig_accumulate(acc, hf_tent_factors_cs(c, s, k), hf_nlp_visible_above(hf_nlp_antiderivative(s_max)));
    }
    return hf_nlp_to_sh(acc);
}

// The key light through a restricted swath (SN08: "small area (key) lights: restrict the azimuthal extent and
// use m = 3 ... acts as a geometric mask, only sample where necessary"): key_azimuths azimuths key_delta apart
// centred on the key light's azimuth gather the occlusion (the band below each horizon), tent-blended and
// projected like the full swath; outside the swath nothing is taken to occlude (the mask), so
// V_key = 1 - Σ_j w_j(φ)·[s < horizon_j]. Times the key light's SH (product matrix), l <= 2 kept. An option for
// comparison with the direct pass's exact shadow rays.
GRID_FN HfSh9Rgb hf_receiver_key(uint rx, uint ry HF_DATA_PARAM) {
    vec2 p0 = hf_receiver_position(rx, ry HF_DATA_ARG);
    float h0 = hf_height_sample(uint(p0.x), uint(p0.y) HF_DATA_ARG);
    uint m = HF_P.key_azimuths;
    float phi_c = atan(HF_P.key_dir.z, HF_P.key_dir.x);
    HfTentScale k = hf_tent_scale(HF_P.key_delta);
    HfNlp g_bottom = hf_nlp_antiderivative(-1.0f);
    HfTrigNlp acc = hf_trig_nlp_zero();
    for (uint j = 0u; j < m; ++j) {
        float phi = phi_c + (float(j) - 0.5f * float(m - 1u)) * HF_P.key_delta;
        float c = cos(phi);
        float s = sin(phi);
        HfNlp g = hf_nlp_antiderivative(hf_horizon_sin(p0, h0, vec2(c, s) HF_DATA_ARG));
        HfNlp occluded;
        HF_UNROLL for (uint q = 0u; q < 6u; ++q) occluded.c[q] = g.c[q] - g_bottom.c[q];
        hf_trig_accumulate(acc, hf_tent_factors_cs(c, s, k), occluded);
    }
    HfSh vis = hf_nlp_to_sh(acc);
    HF_UNROLL for (uint i = 0u; i < 16u; ++i) vis.c[i] = -vis.c[i];
    vis.c[0] += 3.544907702f;  // SH of the constant 1: sqrt(4π)
    HfSh9Rgb r;
    HF_UNROLL for (uint i = 0u; i < 9u; ++i) {
        vec3 row = vec3(0.0f);
        HF_UNROLL for (uint j = 0u; j < 16u; ++j) row += HF_P.key_matrix[i * 16u + j] * vis.c[j];
        r.c[i] = row;
    }
    return r;
}

// Whether the terrain lets light arrive at texel position p0 (height h0) from terrain-frame direction d (unit)
// of a source `max_dist` metres away (k_infinite_distance for a directional light): a march along d's azimuth
// up to the source's horizontal distance; any sample above d's elevation blocks it.
GRID_FN float hf_light_visible(vec2 p0, float h0, vec3 d, float max_dist HF_DATA_PARAM) {
    float c = sqrt(d.x * d.x + d.z * d.z);
    if (c < 1e-6f) return d.y >= 0.0f ? 1.0f : 0.0f;
    vec2 dir = vec2(d.x / c, d.z / c);
    float max_tau = max_dist >= k_infinite_distance ? 1e30f : max_dist * c / HF_P.cell;
    uint spl = HF_P.samples_per_level;
    float ratio = hf_sample_ratio(spl);
    float tau = 1.0f;
    for (uint i = 0u; i < HF_P.max_samples; ++i) {
        if (tau >= max_tau) break;
        vec2 p = p0 + tau * dir;
        if (!hf_inside(p, HF_P.width, HF_P.depth)) break;
        uint level = hf_sample_level(i, spl, HF_P.level_bias, HF_P.levels);
        if (hf_blocking_sin(hf_height_at(p, level HF_DATA_ARG) - h0, tau * HF_P.cell) > d.y) return 0.0f;
        tau *= ratio;
    }
    return 1.0f;
}
#endif

#if defined(HF_USE_HEIGHTS) && defined(HF_USE_LIGHTS)
// Exitant radiance at sample (i, j) from lights [first, first + count) with the terrain's own shadows
// (hf_light_visible): the analytic lights' share of the first bounce's source.
GRID_FN vec3 hf_bounce_lights(uint i, uint j, vec3 albedo, uint first, uint count HF_DATA_PARAM) {
    float h0 = hf_height_sample(i, j HF_DATA_ARG);
    vec3 n_t = hf_sample_normal(i, j HF_DATA_ARG);
    vec3 x_w = transform_point(HF_P.frame, vec3(float(i) * HF_P.cell, h0, float(j) * HF_P.cell));
    vec3 n_w = normalize(transform_vector(HF_P.frame, n_t));
    vec2 p0 = vec2(float(i), float(j));
    vec3 sum = vec3(0.0f);
    for (uint l = first; l < first + count; ++l) {
        GpuLight light = HF_LIGHT(l);
        uint samples = light.kind == k_light_area ? k_hf_area_samples : 1u;
        for (uint k = 0u; k < samples; ++k) {
            vec2 u = vec2((float(k % 2u) + 0.5f) * 0.5f, (float(k / 2u) + 0.5f) * 0.5f);
            LightSample ls = sample_light(light, x_w, n_w, albedo, u, 1.0f / float(samples));
            if (ls.contribution.x + ls.contribution.y + ls.contribution.z <= 0.0f) continue;
            vec3 d_t = normalize(transform_vector(HF_P.inv_frame, ls.direction));
            sum += ls.contribution * hf_light_visible(p0, h0, d_t, ls.distance HF_DATA_ARG);
        }
    }
    return sum;
}
#endif

#if defined(HF_USE_HEIGHTS) && defined(HF_USE_RADIANCE)
GRID_FN vec3 hf_radiance_at(vec2 p, uint level HF_DATA_PARAM) {
    HfTap t = hf_tap(p, level, HF_P.level_w[level], HF_P.level_d[level], HF_P.level_offset[level]);
    vec4 r = t.w.x * HF_RADIANCE(t.i00) + t.w.y * HF_RADIANCE(t.i10) + t.w.z * HF_RADIANCE(t.i01) +
             t.w.w * HF_RADIANCE(t.i11);
    return vec3(r.x, r.y, r.z);
}

// Indirect incident radiance SH of one receiver: along each azimuth the casting set (samples whose blocking
// angle rises above every nearer one) contributes the previous bounce's radiance, read from the radiance
// pyramid level of the sample, over the elevation band it uncovers.
GRID_FN HfSh9Rgb hf_receiver_indirect(uint rx, uint ry HF_DATA_PARAM) {
    vec2 p0 = hf_receiver_position(rx, ry HF_DATA_ARG);
    float h0 = hf_height_sample(uint(p0.x), uint(p0.y) HF_DATA_ARG);
    uint m = HF_P.azimuths;
    uint spl = HF_P.samples_per_level;
    float ratio = hf_sample_ratio(spl);
    HfTentScale k = hf_tent_scale(k_two_pi / float(m));
    HfTrigNlpRgb acc = hf_trig_nlp_rgb_zero();
    for (uint j = 0u; j < m; ++j) {
        float phi = hf_azimuth(j, m, HF_P.phi0);
        float c = cos(phi);
        float s = sin(phi);
        vec2 dir = vec2(c, s);
        HfCast st = hf_cast_begin();
        float tau = 1.0f;
        for (uint i = 0u; i < HF_P.max_samples; ++i) {
            vec2 p = p0 + tau * dir;
            if (!hf_inside(p, HF_P.width, HF_P.depth)) break;
            uint level = hf_sample_level(i, spl, HF_P.level_bias, HF_P.levels);
            float sb = hf_blocking_sin(hf_height_at(p, level HF_DATA_ARG) - h0, tau * HF_P.cell);
            if (sb > st.s_max) hf_cast_step(st, sb, hf_radiance_at(p, level HF_DATA_ARG));
            tau *= ratio;
        }
        hf_trig_accumulate_rgb(acc, hf_tent_factors_cs(c, s, k), st.c);
    }
    return hf_nlp_to_sh9_rgb(acc);
}
#endif

// (V ⊗ L_env)_i, i < 9, through the environment's product matrix (HfParams::sky_matrix).
GRID_FN HfSh9Rgb hf_sky_product(HfSh vis HF_DATA_PARAM) {
    HfSh9Rgb r;
    HF_UNROLL for (uint i = 0u; i < 9u; ++i) {
        vec3 row = vec3(0.0f);
        HF_UNROLL for (uint j = 0u; j < 16u; ++j) row += HF_P.sky_matrix[i * 16u + j] * vis.c[j];
        r.c[i] = row;
    }
    return r;
}

#ifdef HF_USE_SKY
// Sky product SH at texel position g, bilinear between receivers.
GRID_FN HfSh9Rgb hf_sky_at(vec2 g HF_DATA_PARAM) {
    HfTap t = hf_receiver_tap(g, HF_P.subsample, HF_P.rec_w, HF_P.rec_d);
    HfSh9Rgb r;
    HF_UNROLL for (uint c = 0u; c < 9u; ++c) {
        r.c[c] = t.w.x * HF_SKY(t.i00 * 9u + c) + t.w.y * HF_SKY(t.i10 * 9u + c) + t.w.z * HF_SKY(t.i01 * 9u + c) +
                 t.w.w * HF_SKY(t.i11 * 9u + c);
    }
    return r;
}
#endif

#ifdef HF_USE_INDIRECT
GRID_FN HfSh9Rgb hf_indirect_at(vec2 g HF_DATA_PARAM) {
    HfTap t = hf_receiver_tap(g, HF_P.subsample, HF_P.rec_w, HF_P.rec_d);
    HfSh9Rgb r;
    HF_UNROLL for (uint c = 0u; c < 9u; ++c) {
        r.c[c] = t.w.x * HF_INDIRECT(t.i00 * 9u + c) + t.w.y * HF_INDIRECT(t.i10 * 9u + c) +
                 t.w.z * HF_INDIRECT(t.i01 * 9u + c) + t.w.w * HF_INDIRECT(t.i11 * 9u + c);
    }
    return r;
}
#endif

#ifdef HF_USE_KEY
GRID_FN HfSh9Rgb hf_key_at(vec2 g HF_DATA_PARAM) {
    HfTap t = hf_receiver_tap(g, HF_P.subsample, HF_P.rec_w, HF_P.rec_d);
    HfSh9Rgb r;
    HF_UNROLL for (uint c = 0u; c < 9u; ++c) {
        r.c[c] = t.w.x * HF_KEY(t.i00 * 9u + c) + t.w.y * HF_KEY(t.i10 * 9u + c) + t.w.z * HF_KEY(t.i01 * 9u + c) +
                 t.w.w * HF_KEY(t.i11 * 9u + c);
    }
    return r;
}
#endif

// Irradiance at terrain-frame normal n from a (sky product or indirect) l <= 2 SH vector: Σ_i lobe_i(n)·y_i.
// For the sky this is the SH product of visibility and lighting against the BRDF lobe; for the indirect light
// (already occlusion-aware) a plain dot product.
GRID_FN vec3 hf_irradiance(HfSh9Rgb y, vec3 n_terrain) {
    return hf_sh9_irradiance_rgb(hf_sh_diffuse_lobe(hf_sh_axes(n_terrain)), y);
}

// Terrain frame position and shading normal of a G-buffer point (see hf_shade_pixel).
GRID_FN vec2 hf_pixel_grid(vec3 x_w HF_DATA_PARAM) {
    vec3 x_t = transform_point(HF_P.inv_frame, x_w);
    return vec2(x_t.x / HF_P.cell, x_t.z / HF_P.cell);
}
GRID_FN vec3 hf_pixel_normal(vec3 n_w HF_DATA_PARAM) {
    vec3 n_t = normalize(transform_vector(HF_P.inv_frame, n_w));
    // A height field's vertex normals (and so their interpolation) point up; the G-buffer turns a shading
    // normal over when it disagrees with the camera-facing geometric normal (sharp creases), which would
    // make the lobe look into the terrain: turn it back.
    return n_t.y < 0.0f ? -n_t : n_t;
}

#if defined(HF_USE_SKY) && defined(HF_USE_INDIRECT)
struct HfPixel {
    vec3 sky;       // exitant radiance from the environment through the terrain's visibility
    vec3 indirect;  // exitant radiance from the terrain's interreflections
};

// Shading of a terrain surface point x_w (world) with unit normal n_w (world) and albedo, from the receivers'
// SH around it (n_w: the G-buffer's shading normal). Negative irradiance (SH ringing) is clamped to zero.
GRID_FN HfPixel hf_shade_pixel(vec3 x_w, vec3 n_w, vec3 albedo HF_DATA_PARAM) {
    vec2 g = hf_pixel_grid(x_w HF_DATA_ARG);
    vec3 n_t = hf_pixel_normal(n_w HF_DATA_ARG);
    HfPixel px;
    px.sky = albedo * k_inv_pi * max(hf_irradiance(hf_sky_at(g HF_DATA_ARG), n_t), vec3(0.0f));
    px.indirect = albedo * k_inv_pi * max(hf_irradiance(hf_indirect_at(g HF_DATA_ARG), n_t), vec3(0.0f));
    return px;
}
#endif

#if defined(HF_USE_KEY)
// The key light's exitant radiance through the restricted swath at a G-buffer point.
GRID_FN vec3 hf_shade_key(vec3 x_w, vec3 n_w, vec3 albedo HF_DATA_PARAM) {
    vec3 e = hf_irradiance(hf_key_at(hf_pixel_grid(x_w HF_DATA_ARG) HF_DATA_ARG), hf_pixel_normal(n_w HF_DATA_ARG));
    return albedo * k_inv_pi * max(e, vec3(0.0f));
}
#endif

GRID_SHARED_END
#endif
