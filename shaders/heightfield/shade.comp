#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
#extension GL_EXT_control_flow_attributes : require
// Height-field GI: shading of the terrain's pixels at full resolution from the G-buffer normal and albedo and
// the receivers' SH (bilinear between receivers, so sub-sampled visibility/radiance still uses per-pixel
// normals):   sky = albedo/π · Σ lobe(n)·(V ⊗ L_env),   indirect = albedo/π · Σ lobe(n)·L_ind.
// Pixels of other instances get zero (the first terrain's dispatch clears them; later terrains only write
// their own pixels).
#include "shared/heightfield.h"

layout(local_size_x = 8, local_size_y = 8) in;
layout(constant_id = 0) const bool k_key = false;  // also "terrain.key" (the key light's restricted swath)
layout(set = 0, binding = 0, scalar) readonly buffer ParamsBuf { HfParams params; };
layout(set = 0, binding = 1, scalar) readonly buffer SkyBuf { vec3 hf_sky[]; };
layout(set = 0, binding = 2, scalar) readonly buffer IndBuf { vec3 hf_indirect[]; };
layout(set = 0, binding = 3, rg32ui) uniform readonly uimage2D g_ids;
layout(set = 0, binding = 4, rgba32f) uniform readonly image2D g_position;
layout(set = 0, binding = 5, rgba32f) uniform readonly image2D g_normal;
layout(set = 0, binding = 6, rgba32f) uniform readonly image2D g_albedo;
layout(set = 0, binding = 7, rgba32f) uniform image2D out_gi;
layout(set = 0, binding = 8, rgba32f) uniform image2D out_sky;
layout(set = 0, binding = 9, rgba32f) uniform image2D out_indirect;
layout(set = 0, binding = 10, scalar) readonly buffer KeyBuf { vec3 hf_key[]; };
layout(set = 0, binding = 11, rgba32f) uniform image2D out_key;
layout(push_constant) uniform Push {
    uint width;
    uint height;
    uint accumulate;   // 0: the first terrain (writes every pixel)
} pc;

#define HF_USE_SKY 1
#define HF_USE_INDIRECT 1
#define HF_USE_KEY 1
#include "shared/heightfield_march.h"

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= int(pc.width) || p.y >= int(pc.height)) return;
    bool mine = imageLoad(g_ids, p).x == params.instance_id;
    if (!mine) {
        if (pc.accumulate == 0u) {
            imageStore(out_gi, p, vec4(0.0));
            imageStore(out_sky, p, vec4(0.0));
            imageStore(out_indirect, p, vec4(0.0));
            if (k_key) imageStore(out_key, p, vec4(0.0));
        }
        return;
    }
    vec3 x = imageLoad(g_position, p).xyz;
    vec3 n = imageLoad(g_normal, p).xyz;
    vec3 albedo = imageLoad(g_albedo, p).rgb;
    HfPixel px = hf_shade_pixel(x, n, albedo);
    if (k_key) imageStore(out_key, p, vec4(hf_shade_key(x, n, albedo), 1.0));
    imageStore(out_gi, p, vec4(px.sky + px.indirect, 1.0));
    imageStore(out_sky, p, vec4(px.sky, 1.0));
    imageStore(out_indirect, p, vec4(px.indirect, 1.0));
}
