#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_samplerless_texture_functions : require
// interleave-gbuffer: de-interleaved pixel d takes the G-buffer of its screen pixel (shared/lgh_splat.h), depth
// included (written as the fragment's depth, so the splat's depth test works per tile); the padding beyond the
// screen gets no geometry and the far depth.
#include "shared/lgh_splat.h"

layout(set = 0, binding = 0, rgba32f) uniform readonly image2D g_position;
layout(set = 0, binding = 1, rgba32f) uniform readonly image2D g_normal;
layout(set = 0, binding = 2, rgba32f) uniform readonly image2D g_albedo;
layout(set = 0, binding = 3, rgba32f) uniform readonly image2D g_motion;
layout(set = 0, binding = 4) uniform texture2D g_depth;
layout(push_constant) uniform Push { uint n; uint width; uint height; uint tile_w; uint tile_h; } pc;

layout(location = 0) out vec4 o_position;
layout(location = 1) out vec4 o_normal;
layout(location = 2) out vec4 o_albedo;
layout(location = 3) out vec4 o_motion;

void main() {
    InterleaveLayout l = InterleaveLayout(pc.n, pc.width, pc.height, pc.tile_w, pc.tile_h);
    uvec2 s = interleave_screen_pixel(l, uvec2(gl_FragCoord.xy));
    if (s.x < pc.width && s.y < pc.height) {
        ivec2 p = ivec2(s);
        o_position = imageLoad(g_position, p);
        o_normal = imageLoad(g_normal, p);
        o_albedo = imageLoad(g_albedo, p);
        o_motion = imageLoad(g_motion, p);
        gl_FragDepth = texelFetch(g_depth, p, 0).x;
    } else {
        o_position = vec4(0.0);
        o_normal = vec4(0.0);
        o_albedo = vec4(0.0);
        o_motion = vec4(0.0);
        gl_FragDepth = 1.0;
    }
}
