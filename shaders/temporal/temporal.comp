#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
// temporal: reprojects last frame's accumulated S and U (the shadow ratio's terms) through the G-buffer's motion,
// keeps them where the same surface was visible, clamps them to the current neighbourhood and blends the current
// values in with weight 1/n (shared/temporal.h has the rules, the history fix included). Writes this frame's S
// and U history (what the ratio denoise reads), the surface it saw (normal, view depth) and the per-pixel state
// (instance + 1, length n, the unshadowed splat's luminance).
#include "include/scene.glsl"
#include "shared/temporal.h"

layout(local_size_x = 8, local_size_y = 8) in;
SCENE_FRAME(0)
layout(set = 0, binding = 1, rgba32f) uniform readonly image2D cur_s;
layout(set = 0, binding = 2, rgba32f) uniform readonly image2D cur_u;
layout(set = 0, binding = 3, rg32ui) uniform readonly uimage2D g_ids;   // x = instance + 1
layout(set = 0, binding = 15, rgba32f) uniform readonly image2D splat;   // the unshadowed splat
layout(set = 0, binding = 4, rgba32f) uniform readonly image2D g_position;
layout(set = 0, binding = 5, rgba32f) uniform readonly image2D g_normal;
layout(set = 0, binding = 6, rgba32f) uniform readonly image2D g_motion;
layout(set = 0, binding = 7, rgba32f) uniform readonly image2D prev_s;
layout(set = 0, binding = 8, rgba32f) uniform readonly image2D prev_u;
layout(set = 0, binding = 9, rgba32f) uniform readonly image2D prev_surface;   // normal, view depth
layout(set = 0, binding = 10, rgba32ui) uniform readonly uimage2D prev_state;  // instance + 1, length, splat bits
layout(set = 0, binding = 11, rgba32f) uniform writeonly image2D out_s;
layout(set = 0, binding = 12, rgba32f) uniform writeonly image2D out_u;
layout(set = 0, binding = 13, rgba32f) uniform writeonly image2D out_surface;
layout(set = 0, binding = 14, rgba32ui) uniform writeonly uimage2D out_state;
layout(push_constant, scalar) uniform Push { TemporalParams tp; } pc;

#include "temporal/reproject.glsl"

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (!inside(p)) return;
    uint instance = imageLoad(g_ids, p).x;
    vec3 s = imageLoad(cur_s, p).rgb, u = imageLoad(cur_u, p).rgb;
    if (instance == 0u) {   // background: no surface, no history
        imageStore(out_s, p, vec4(s, 1.0));
        imageStore(out_u, p, vec4(u, 1.0));
        imageStore(out_surface, p, vec4(0.0));
        imageStore(out_state, p, uvec4(0u));
        return;
    }
    vec3 n = imageLoad(g_normal, p).xyz;
    vec4 m = imageLoad(g_motion, p);
    vec2 q = vec2(p) + vec2(0.5) + m.xy;   // last frame's pixel coordinates of this surface point
    float current_splat = luminance(imageLoad(splat, p).rgb);
    ivec2 base, nearest;
    vec4 w;
    float wsum;
    bool kept = reproject(q, instance, n, m.w, base, w, wsum, nearest);
    uint previous_length = 0u;
    float previous_splat = 0.0;
    vec3 hs = vec3(0.0), hu = vec3(0.0);
    if (kept) {
        uvec4 ps = imageLoad(prev_state, nearest);
        previous_length = ps.y;
        previous_splat = uintBitsToFloat(ps.z);
        TEMPORAL_GATHER(hs, prev_s, base, w, wsum);
        TEMPORAL_GATHER(hu, prev_u, base, w, wsum);
    }
    if (kept && temporal_light_reset(pc.tp, previous_splat, current_splat)) kept = false;
    // The current 3x3 neighbourhood: statistics of every surface pixel (the clamp) and the mean over the pixels of
    // the same surface (the history fix).
    vec3 ms = vec3(0.0), ms2 = vec3(0.0), mu = vec3(0.0), mu2 = vec3(0.0), fs = vec3(0.0), fu = vec3(0.0);
    float count = 0.0, same = 0.0;
    for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
            ivec2 t = p + ivec2(dx, dy);
            if (!inside(t)) continue;
            uint it = imageLoad(g_ids, t).x;
            if (it == 0u) continue;
            vec3 a = imageLoad(cur_s, t).rgb, b = imageLoad(cur_u, t).rgb;
            ms += a;
            ms2 += a * a;
            mu += b;
            mu2 += b * b;
            count += 1.0;
            if (temporal_tap_ok(pc.tp, instance, n, m.z, it, imageLoad(g_normal, t).xyz, imageLoad(g_motion, t).z)) {
                fs += a;
                fu += b;
                same += 1.0;
            }
        }
    }
    if (kept) {
        hs = temporal_clamp(pc.tp, hs, ms / count, ms2 / count);
        hu = temporal_clamp(pc.tp, hu, mu / count, mu2 / count);
    }
    uint len = temporal_length(pc.tp, kept, previous_length);
    if (temporal_fix(pc.tp, len)) {   // the centre itself is always among `same`
        s = fs / same;
        u = fu / same;
    }
    imageStore(out_s, p, vec4(temporal_blend(hs, s, len), 1.0));
    imageStore(out_u, p, vec4(temporal_blend(hu, u, len), 1.0));
    imageStore(out_surface, p, vec4(n, view_depth(frame.camera.view_proj, imageLoad(g_position, p).xyz)));
    imageStore(out_state, p, uvec4(instance, len, floatBitsToUint(current_splat), 0u));
}
