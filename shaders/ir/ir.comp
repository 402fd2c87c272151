#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
#extension GL_EXT_control_flow_attributes : require
// Brute-force instant radiosity: every VPL's clamped contribution (shared/vpl.h) at every pixel, with a
// shadow ray per VPL when visibility is on. The VPLs are split into chunks of `vpls_per_dispatch`, one
// dispatch each (rays per invocation x the traversal bound stay below llvmpipe's loop cap); chunks after
// the first add to the image.
#include "include/scene.glsl"
#include "shared/lights.h"
#include "shared/ray.h"
#include "shared/vpl.h"

#define BVH_BINDING 7
#define BVH_MAX_ITERATIONS 2048u
#include "bvh/traverse.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(constant_id = 0) const bool k_visibility = true;
SCENE_FRAME(0)
layout(set = 0, binding = 1, scalar) readonly buffer VplBuf { Vpl vpls[]; };
layout(set = 0, binding = 2, std430) readonly buffer CountBuf { uint vpl_count; uint overflow; } count;
layout(set = 0, binding = 3, rgba32f) uniform readonly image2D g_position;
layout(set = 0, binding = 4, rgba32f) uniform readonly image2D g_normal;
layout(set = 0, binding = 5, rgba32f) uniform readonly image2D g_albedo;
layout(set = 0, binding = 6, rgba32f) uniform image2D out_indirect;
layout(set = 0, binding = 8, std430) buffer Counters { uint bound_hits; } counters;
layout(push_constant) uniform Push { uint first_vpl; uint vpls_per_dispatch; uint accumulate; float eps2; } pc;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= int(frame.width) || p.y >= int(frame.height)) return;
    vec3 sum = pc.accumulate != 0u ? imageLoad(out_indirect, p).rgb : vec3(0.0);
    vec4 pos = imageLoad(g_position, p);
    uint end = min(pc.first_vpl + pc.vpls_per_dispatch, count.vpl_count);
    if (pos.w > 0.0) {
        vec3 x = pos.xyz;
        vec3 n = imageLoad(g_normal, p).xyz;
        vec3 albedo = imageLoad(g_albedo, p).rgb;
        for (uint i = pc.first_vpl; i < end; ++i) {
            Vpl v = vpls[i];
            vec3 c = vpl_contribution(v, x, n, albedo, pc.eps2);
            if (c.x + c.y + c.z <= 0.0) continue;
            if (k_visibility) {
                Ray r = point_shadow_ray(x, n, v.position, frame.ray_epsilon);
                Hit h = bvh_any_hit(r);
                if ((h.status & k_hit_status_bound) != 0u) atomicAdd(counters.bound_hits, 1u);
                if (h.t < r.tmax) continue;
            }
            sum += c;
        }
    }
    imageStore(out_indirect, p, vec4(sum, 1.0));
}
