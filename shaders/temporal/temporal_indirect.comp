#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
// temporal-indirect (temporal.indirect = on): accumulates the final shadowed indirect light after the ratio denoise,
// through the same reprojection taps as the S and U filter, once the pixel's S and U history runs at its cap
// (shared/temporal.h), the history clamped to the current 3x3 neighbourhood. The output's alpha is its own history
// length.
#include "shared/color.h"
#include "shared/temporal.h"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba32f) uniform readonly image2D cur_indirect;   // this frame's denoised indirect
layout(set = 0, binding = 1, rg32ui) uniform readonly uimage2D g_ids;         // x = instance + 1
layout(set = 0, binding = 2, rgba32f) uniform readonly image2D g_normal;
layout(set = 0, binding = 3, rgba32f) uniform readonly image2D g_motion;
layout(set = 0, binding = 4, rgba32ui) uniform readonly uimage2D state;       // this frame's: instance + 1, length
layout(set = 0, binding = 5, rgba32f) uniform readonly image2D prev_surface;   // normal, view depth
layout(set = 0, binding = 6, rgba32ui) uniform readonly uimage2D prev_state;
layout(set = 0, binding = 7, rgba32f) uniform readonly image2D prev_indirect;   // a = its history length
layout(set = 0, binding = 8, rgba32f) uniform writeonly image2D out_indirect;
layout(push_constant, scalar) uniform Push { TemporalParams tp; } pc;   // history_valid: the indirect history's

#include "temporal/reproject.glsl"

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (!inside(p)) return;
    vec3 c = imageLoad(cur_indirect, p).rgb;
    uint instance = imageLoad(g_ids, p).x;
    vec3 n = imageLoad(g_normal, p).xyz;
    vec4 m = imageLoad(g_motion, p);
    ivec2 base, nearest;
    vec4 w;
    float wsum;
    uint len = 1u;
    if (instance != 0u && reproject(vec2(p) + vec2(0.5) + m.xy, instance, n, m.w, base, w, wsum, nearest))
        len = temporal_indirect_length(pc.tp, imageLoad(state, p).y, uint(imageLoad(prev_indirect, nearest).a));
    if (len <= 1u) {
        imageStore(out_indirect, p, vec4(c, 1.0));
        return;
    }
    vec3 h;
    TEMPORAL_GATHER(h, prev_indirect, base, w, wsum);
    vec3 mean = vec3(0.0), mean_sq = vec3(0.0);
    float count = 0.0;
    for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
            ivec2 t = p + ivec2(dx, dy);
            if (!inside(t) || imageLoad(g_ids, t).x == 0u) continue;
            vec3 a = imageLoad(cur_indirect, t).rgb;
            mean += a;
            mean_sq += a * a;
            count += 1.0;
        }
    }
    h = temporal_clamp(pc.tp, h, mean / count, mean_sq / count);
    imageStore(out_indirect, p, vec4(temporal_blend(h, c, len), float(len)));
}
