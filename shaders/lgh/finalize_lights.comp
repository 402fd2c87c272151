#version 460
#extension GL_GOOGLE_include_directive : require
// lgh-compact, last step: each level's range in the instance buffer and the total.
#define LGH_HEADER_WRITE
layout(local_size_x = 1) in;
#include "lgh/common.glsl"

layout(push_constant, scalar) uniform Push {
    uint64_t prefix;
} pc;

void main() {
    UintRef prefix = UintRef(pc.prefix);
    for (uint l = 1u; l <= k_lgh_max_levels; ++l) {
        LghLevel lv = hdr.level[l - 1u];
        uint a = prefix.v[lv.first];
        uint b = prefix.v[lv.first + lv.count];
        hdr.level[l - 1u].light_first = a;
        hdr.level[l - 1u].light_count = lv.count == 0u ? 0u : b - a;
    }
    hdr.lights = prefix.v[hdr.vertices];
}
