#version 460
#extension GL_GOOGLE_include_directive : require
// interleave-filter: one axis of the geometry-aware separable Gaussian over up to three re-interleaved images
// (splat, S, U) with the same weights: from the centre the walk along the axis stops at the first pair of
// neighbours with a depth or normal discontinuity (shared/lgh_splat.h); weights renormalised by their sum.
// On albedo-demodulated values, modulated again by the centre's albedo; pixels without geometry or albedo keep
// their value. Bounded: 2 x 4 taps.
#include "shared/lgh_splat.h"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba32f) uniform readonly image2D in0;
layout(set = 0, binding = 1, rgba32f) uniform readonly image2D in1;
layout(set = 0, binding = 2, rgba32f) uniform readonly image2D in2;
layout(set = 0, binding = 3, rgba32f) uniform writeonly image2D out0;
layout(set = 0, binding = 4, rgba32f) uniform writeonly image2D out1;
layout(set = 0, binding = 5, rgba32f) uniform writeonly image2D out2;
layout(set = 0, binding = 6, rgba32f) uniform readonly image2D g_position;   // w > 0 on geometry
layout(set = 0, binding = 7, rgba32f) uniform readonly image2D g_normal;
layout(set = 0, binding = 8, rgba32f) uniform readonly image2D g_motion;     // z = distance to the eye
layout(set = 0, binding = 9, rgba32f) uniform readonly image2D g_albedo;
layout(push_constant) uniform Push {
    uint axis; uint width; uint height; uint count; float depth_threshold; float normal_threshold;
} pc;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= int(pc.width) || p.y >= int(pc.height)) return;
    vec4 a = imageLoad(in0, p), b = imageLoad(in1, p), c = imageLoad(in2, p);
    vec3 albedo_p = imageLoad(g_albedo, p).rgb;
    if (interleave_filter_receiver(imageLoad(g_position, p).w, albedo_p)) {
        float zp = imageLoad(g_motion, p).z;
        vec3 np = imageLoad(g_normal, p).xyz;
        vec3 sa = interleave_demodulate(a.rgb, albedo_p);
        vec3 sb = interleave_demodulate(b.rgb, albedo_p);
        vec3 sc = interleave_demodulate(c.rgb, albedo_p);
        float wsum = 1.0;
        ivec2 step = pc.axis == 0u ? ivec2(1, 0) : ivec2(0, 1);
        ivec2 size = ivec2(pc.width, pc.height);
        for (int dir = -1; dir <= 1; dir += 2) {
            float z_prev = zp;
            vec3 n_prev = np;
            for (int k = 1; k <= k_interleave_filter_radius; ++k) {
                ivec2 q = p + step * (dir * k);
                if (q.x < 0 || q.y < 0 || q.x >= size.x || q.y >= size.y) break;
                vec3 albedo_q = imageLoad(g_albedo, q).rgb;
                bool gq = interleave_filter_receiver(imageLoad(g_position, q).w, albedo_q);
                float zq = imageLoad(g_motion, q).z;
                vec3 nq = imageLoad(g_normal, q).xyz;
                if (interleave_discontinuity(true, gq, z_prev, zq, n_prev, nq, pc.depth_threshold, pc.normal_threshold))
                    break;
                float w = interleave_filter_tap(k);
                sa += w * interleave_demodulate(imageLoad(in0, q).rgb, albedo_q);
                sb += w * interleave_demodulate(imageLoad(in1, q).rgb, albedo_q);
                sc += w * interleave_demodulate(imageLoad(in2, q).rgb, albedo_q);
                wsum += w;
                z_prev = zq;
                n_prev = nq;
            }
        }
        a = vec4(sa / wsum * albedo_p, a.w);
        b = vec4(sb / wsum * albedo_p, b.w);
        c = vec4(sc / wsum * albedo_p, c.w);
    }
    imageStore(out0, p, a);
    if (pc.count > 1u) imageStore(out1, p, b);
    if (pc.count > 2u) imageStore(out2, p, c);
}
