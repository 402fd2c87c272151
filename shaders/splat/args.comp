#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
// The splat's indirect draws from the LGH header and the VPL count the GPU wrote: one non-instanced triangle list
// with a 6-vertex quad per grid light, and one per raw VPL when level 0 is drawn (lgh.min_level = 0). Not one
// instance per light: lavapipe runs its vertex pipeline once per instance, which cost ~7 us a light (cornell, 225K
// grid lights: 1.7 s of a 64x36 splat) where a single draw shades the vertices in batches.
#include "shared/lgh.h"

layout(local_size_x = 1) in;
layout(set = 0, binding = 0, scalar) readonly buffer HeaderBuf { LghHeader hdr; };
layout(set = 0, binding = 1, std430) readonly buffer CountBuf { uint vpl_count; uint overflow; } count;
layout(set = 0, binding = 2, std430) writeonly buffer ArgsBuf { uvec4 draws[2]; } args;
layout(push_constant) uniform Push { uint min_level; uint vpl_capacity; uint light_capacity; } pc;

void main() {
    uint lights = hdr.levels >= 1u ? min(hdr.lights, pc.light_capacity) : 0u;
    args.draws[0] = uvec4(6u * lights, 1u, 0u, 0u);
    uint vpls = pc.min_level == 0u ? min(count.vpl_count, pc.vpl_capacity) : 0u;
    args.draws[1] = uvec4(6u * vpls, 1u, 0u, 0u);
}
