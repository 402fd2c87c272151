#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
#extension GL_EXT_control_flow_attributes : require
// Height-field GI: level 0 of a bounce's radiance pyramid, the exitant radiance of every height sample.
//   first bounce (k_from_indirect = false): albedo/π · (sky irradiance through the visibility SH + the analytic
//     lights with the terrain's own shadows) + emission; the lights come in chunks (push constants), chunks
//     after the first add to what is stored.
//   later bounces: albedo/π · the previous bounce's indirect irradiance.
// The texel normal is the terrain mesh's vertex normal; sky-product / indirect SH are bilinear between receivers.
#include "include/scene.glsl"
#include "shared/heightfield.h"

layout(local_size_x = 8, local_size_y = 8) in;
layout(constant_id = 0) const bool k_from_indirect = false;
layout(set = 0, binding = 0, scalar) readonly buffer ParamsBuf { HfParams params; };
layout(set = 0, binding = 1, scalar) readonly buffer HeightBuf { float hf_heights[]; };
layout(set = 0, binding = 2, scalar) readonly buffer SkyBuf { vec3 hf_sky[]; };
layout(set = 0, binding = 3, scalar) readonly buffer IndBuf { vec3 hf_indirect[]; };
layout(set = 0, binding = 4, scalar) buffer RadianceBuf { vec4 hf_radiance_out[]; };
SCENE_LIGHTS(5)
SCENE_MATERIALS(6)
SCENE_TEXTURES(7)
SCENE_TEXELS(8)
layout(push_constant) uniform Push {
    uint first_light;
    uint light_count;
    uint accumulate;   // 0: store (sky + emission + this chunk); 1: add this chunk of lights
} pc;

#define HF_USE_HEIGHTS 1
#define HF_USE_SKY 1
#define HF_USE_INDIRECT 1
#define HF_USE_LIGHTS 1
#include "shared/heightfield_march.h"
#include "include/material.glsl"

void main() {
    uvec2 t = gl_GlobalInvocationID.xy;
    if (t.x >= params.width || t.y >= params.depth) return;
    uint index = t.y * params.width + t.x;
    GpuMaterial m = materials[params.material];
    vec3 albedo = material_albedo(m, hf_sample_uv(t.x, t.y, params.width, params.depth));
    vec2 g = vec2(t);
    vec3 n = hf_sample_normal(t.x, t.y);
    vec3 radiance;
    if (k_from_indirect) {
        radiance = albedo * k_inv_pi * hf_irradiance(hf_indirect_at(g), n);
    } else {
        radiance = pc.accumulate != 0u ? hf_radiance_out[index].xyz : albedo * k_inv_pi *
                   hf_irradiance(hf_sky_at(g), n) + m.emission;
        radiance += hf_bounce_lights(t.x, t.y, albedo, pc.first_light, pc.light_count);
    }
    if (any(isnan(radiance)) || any(isinf(radiance))) radiance = vec3(0.0);
    hf_radiance_out[index] = vec4(radiance, 1.0);
}
