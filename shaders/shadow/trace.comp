#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
// shadow-trace: per pixel and sub-sample, the race's winner (the slot's low word), its jittered position
// regenerated from the same hash, U = F Σf / f and S = U V with an any-hit ray; averaged over the k sub-samples.
#include "include/scene.glsl"
#include "shared/lgh_shadow.h"
#include "shared/lights.h"
#include "shared/ray.h"

#define BVH_BINDING 9
#define BVH_MAX_ITERATIONS 2048u
#include "bvh/traverse.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(constant_id = 0) const uint k_profile = 0u;   // k_lgh_profile_cosine (VPLs) or _isotropic (point lights)
SCENE_FRAME(0)
layout(set = 0, binding = 1, scalar) readonly buffer HeaderBuf { LghHeader hdr; };
layout(set = 0, binding = 2, scalar) readonly buffer LightBuf { GridLight lights[]; };
layout(set = 0, binding = 3, std430) readonly buffer SlotBuf { uint64_t slots[]; };
layout(set = 0, binding = 4, rgba32f) uniform readonly image2D g_position;
layout(set = 0, binding = 5, rgba32f) uniform readonly image2D g_normal;
layout(set = 0, binding = 6, rgba32f) uniform readonly image2D g_albedo;
// Σf of sub-samples 4t..4t+3 in target t (unused targets are bound to target 0).
layout(set = 0, binding = 7, rgba32f) uniform readonly image2D sums0;
layout(set = 0, binding = 12, rgba32f) uniform readonly image2D sums1;
layout(set = 0, binding = 13, rgba32f) uniform readonly image2D sums2;
layout(set = 0, binding = 14, rgba32f) uniform readonly image2D sums3;
layout(set = 0, binding = 8, rgba32f) uniform writeonly image2D out_s;
layout(set = 0, binding = 10, rgba32f) uniform writeonly image2D out_u;
layout(set = 0, binding = 11, std430) buffer Counters { uint bound_hits; } counters;
layout(push_constant) uniform Push {
    float alpha; float eps2; uint min_level; uint width;
    uint samples; uint shadow_min_level; float jitter; uint frame_seed;
    uint interleave; uint tile_w; uint tile_h; uint height;
} pc;

float weight_sum(ivec2 px, uint m) {
    uint t = m / 4u;
    vec4 v = t == 0u ? imageLoad(sums0, px)
                     : (t == 1u ? imageLoad(sums1, px) : (t == 2u ? imageLoad(sums2, px) : imageLoad(sums3, px)));
    return v[m % 4u];
}

void main() {
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    // The de-interleaved image (the screen when interleave = 1).
    uint fb_w = pc.tile_w * pc.interleave, fb_h = pc.tile_h * pc.interleave;
    if (px.x >= int(fb_w) || px.y >= int(fb_h)) return;
    vec4 pos = imageLoad(g_position, px);
    vec3 s_sum = vec3(0.0), u_sum = vec3(0.0);
    if (pos.w > 0.0) {
        vec3 x = pos.xyz;
        vec3 n = imageLoad(g_normal, px).xyz;
        vec3 albedo = imageLoad(g_albedo, px).rgb;
        SplatParams p;
        p.alpha = pc.alpha;
        p.h1 = hdr.level[0].spacing;
        p.eps2 = pc.eps2;
        p.min_level = pc.min_level;
        p.top_level = hdr.levels;
        p.profile = k_profile;
        ShadowParams sh = ShadowParams(pc.samples, pc.shadow_min_level, pc.jitter, pc.frame_seed);
        InterleaveLayout il = InterleaveLayout(pc.interleave, pc.width, pc.height, pc.tile_w, pc.tile_h);
        uint pixel = interleave_hash_pixel(il, uvec2(px));      // the screen pixel's index
        uint slot_pixel = uint(px.y) * fb_w + uint(px.x);
        float scale = interleave_scale(pc.interleave);
        for (uint m = 0u; m < pc.samples; ++m) {
            uint64_t slot = slots[slot_pixel * pc.samples + m];
            if (slot == ~uint64_t(0)) continue;
            uint id = uint(slot & 0xffffffffUL);
            GridLight g = lights[id];
            ShadowCandidate c = shadow_candidate(p, sh, pixel, m, id, g, g.intensity * scale, x, n, albedo);
            float wsum = weight_sum(px, m);
            vec3 u = shadow_unshadowed_estimate(c, wsum);
            if (u.x + u.y + u.z <= 0.0) continue;
            u_sum += u;
            vec3 to_light = c.position - x;
            float d = length(to_light);
            vec3 dir = to_light / d;
            vec3 o = offset_ray_origin(x, n, dir, frame.ray_epsilon);
            float tmax = shadow_ray_length(d, g.spread, frame.ray_epsilon);
            Hit h = bvh_any_hit(make_ray(o, 0.0, dir, tmax));
            if ((h.status & k_hit_status_bound) != 0u) atomicAdd(counters.bound_hits, 1u);
            if (!(h.t < tmax)) s_sum += u;
        }
        float inv = 1.0 / float(max(pc.samples, 1u));
        s_sum *= inv;
        u_sum *= inv;
    }
    imageStore(out_s, px, vec4(s_sum, 1.0));
    imageStore(out_u, px, vec4(u_sum, 1.0));
}
