#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
#extension GL_EXT_control_flow_attributes : require
// Direct light from the analytic lights with shadow rays. The frame's (light, sample) pairs are split into
// chunks of at most `k_max_rays` rays, one dispatch each (llvmpipe ends a shader's loops after 65,535
// iterations per invocation: a chunk's rays times the traversal bound stay below it); chunks after the first
// add to the image.
#include "include/scene.glsl"
#include "shared/color.h"
#include "shared/lights.h"
#include "shared/random.h"
#include "shared/ray.h"

#define BVH_BINDING 6
#define BVH_MAX_ITERATIONS 2048u
#include "bvh/traverse.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(constant_id = 0) const bool k_shadows = true;
SCENE_FRAME(0)
SCENE_LIGHTS(1)
layout(set = 0, binding = 2, rgba32f) uniform readonly image2D g_position;
layout(set = 0, binding = 3, rgba32f) uniform readonly image2D g_normal;
layout(set = 0, binding = 4, rgba32f) uniform readonly image2D g_albedo;
layout(set = 0, binding = 5, rgba32f) uniform image2D out_direct;
layout(set = 0, binding = 7, std430) buffer Counters { uint bound_hits; } counters;
layout(push_constant) uniform Push {
    uint first_light;   // the chunk starts at sample `first_sample` of light `first_light`
    uint first_sample;
    uint rays;          // (light, sample) pairs in this chunk
    uint accumulate;    // 0 for the first chunk
    uint area_samples;
} pc;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= int(frame.width) || p.y >= int(frame.height)) return;
    vec3 sum = pc.accumulate != 0u ? imageLoad(out_direct, p).rgb : vec3(0.0);
    vec4 pos = imageLoad(g_position, p);
    if (pos.w > 0.0) {
        vec3 x = pos.xyz;
        vec3 n = imageLoad(g_normal, p).xyz;
        vec3 albedo = imageLoad(g_albedo, p).rgb;
        uint pixel = uint(p.y) * frame.width + uint(p.x);
        uint light = pc.first_light;
        uint sample_index = pc.first_sample;
        for (uint r = 0u; r < pc.rays; ++r) {
            GpuLight l = lights[light];
            uint count = light_sample_count(l, pc.area_samples);
            vec2 u = stratified_sample(sample_index, count, hash3(pixel, light, frame.seed));
            LightSample s = sample_light(l, x, n, albedo, u, 1.0 / float(count));
            if (luminance(s.contribution) > 0.0) {
                float visible = 1.0;
                if (k_shadows) {
                    Ray r = light_shadow_ray(s, x, n, frame.ray_epsilon);
                    Hit h = bvh_any_hit(r);
                    if ((h.status & k_hit_status_bound) != 0u) atomicAdd(counters.bound_hits, 1u);
                    visible = h.t < r.tmax ? 0.0 : 1.0;
                }
                sum += s.contribution * visible;
            }
            sample_index += 1u;
            if (sample_index >= count) {
                sample_index = 0u;
                light += 1u;
            }
        }
    }
    imageStore(out_direct, p, vec4(sum, 1.0));
}
