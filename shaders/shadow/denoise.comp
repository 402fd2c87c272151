#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
// shadow-denoise: one à-trous step (taps `step` pixels apart) over S and U with the same edge-stopping weights
// (distance to the eye, normal, luminance of the unshadowed splat); the last step also writes the shadowed
// indirect light: splat x R, R = lum(S) / lum(U) (1 where U is tiny).
#include "shared/lgh_shadow.h"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba32f) uniform readonly image2D in_s;
layout(set = 0, binding = 1, rgba32f) uniform readonly image2D in_u;
layout(set = 0, binding = 2, rgba32f) uniform writeonly image2D out_s;
layout(set = 0, binding = 3, rgba32f) uniform writeonly image2D out_u;
layout(set = 0, binding = 4, rgba32f) uniform readonly image2D g_normal;
layout(set = 0, binding = 5, rgba32f) uniform readonly image2D g_motion;   // z = distance to the eye
layout(set = 0, binding = 6, rgba32f) uniform readonly image2D splat;
layout(set = 0, binding = 7, rgba32f) uniform writeonly image2D out_indirect;
layout(push_constant) uniform Push { int step; uint last; uint width; uint height; } pc;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = ivec2(pc.width, pc.height);
    if (p.x >= size.x || p.y >= size.y) return;
    vec4 np = imageLoad(g_normal, p);
    vec3 a = imageLoad(splat, p).rgb;
    vec3 s = vec3(0.0), u = vec3(0.0);
    if (dot(np.xyz, np.xyz) > 0.0) {   // geometry (the background has no normal)
        float zp = imageLoad(g_motion, p).z;
        float lp = luminance(a);
        float wsum = 0.0;
        for (int dy = -2; dy <= 2; ++dy) {
            for (int dx = -2; dx <= 2; ++dx) {
                ivec2 q = clamp(p + ivec2(dx, dy) * pc.step, ivec2(0), size - 1);
                vec3 nq = imageLoad(g_normal, q).xyz;
                float w = atrous_tap(dx) * atrous_tap(dy) *
                          atrous_weight(zp, imageLoad(g_motion, q).z, np.xyz, nq, lp, luminance(imageLoad(splat, q).rgb));
                s += w * imageLoad(in_s, q).rgb;
                u += w * imageLoad(in_u, q).rgb;
                wsum += w;
            }
        }
        if (wsum > 0.0) {
            s /= wsum;
            u /= wsum;
        }
    }
    imageStore(out_s, p, vec4(s, 1.0));
    imageStore(out_u, p, vec4(u, 1.0));
    if (pc.last != 0u) imageStore(out_indirect, p, vec4(a * shadow_ratio(s, u), 1.0));
}
