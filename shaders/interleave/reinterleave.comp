#version 460
#extension GL_GOOGLE_include_directive : require
// interleave-merge: screen pixel (x, y) takes its de-interleaved pixel's value, for up to three images (the
// splat, S, U; unused bindings repeat the first).
#include "shared/lgh_splat.h"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba32f) uniform readonly image2D in0;
layout(set = 0, binding = 1, rgba32f) uniform readonly image2D in1;
layout(set = 0, binding = 2, rgba32f) uniform readonly image2D in2;
layout(set = 0, binding = 3, rgba32f) uniform writeonly image2D out0;
layout(set = 0, binding = 4, rgba32f) uniform writeonly image2D out1;
layout(set = 0, binding = 5, rgba32f) uniform writeonly image2D out2;
layout(push_constant) uniform Push { uint n; uint width; uint height; uint tile_w; uint tile_h; uint count; } pc;

void main() {
    uvec2 s = gl_GlobalInvocationID.xy;
    if (s.x >= pc.width || s.y >= pc.height) return;
    InterleaveLayout l = InterleaveLayout(pc.n, pc.width, pc.height, pc.tile_w, pc.tile_h);
    ivec2 d = ivec2(interleave_tile_pixel(l, s));
    imageStore(out0, ivec2(s), imageLoad(in0, d));
    if (pc.count > 1u) imageStore(out1, ivec2(s), imageLoad(in1, d));
    if (pc.count > 2u) imageStore(out2, ivec2(s), imageLoad(in2, d));
}
