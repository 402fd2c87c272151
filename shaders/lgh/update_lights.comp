#version 460
#extension GL_GOOGLE_include_directive : require
// lgh-update-lights (issue D1), after the first update since a build only: the build compacted the lights of the
// emitting vertices, an update keeps a light per vertex slot (render/lgh/storage.h), so every stored vertex's light
// is written at its slot once. (Later updates write the lights of the vertices they change, in lgh-update-level1 and
// lgh-update-gather; the slots of vanished vertices got empty lights in lgh-update-slots.)
layout(local_size_x = 64) in;
#define LGH_FIXED 1
#include "lgh/common.glsl"
#include "lgh/sums.glsl"

layout(push_constant, scalar) uniform Push {
    uint64_t keys;
    uint64_t slots;
    uint64_t sums;
    uint64_t lights;
} pc;

void main() {
    uint i = linear_invocation_index();
    if (i >= hdr.vertices) return;
    uint slot = UintRef(pc.slots).v[i];
    uvec3 v = lgh_unpack_vertex(UintRef(pc.keys).v[i]);
    LightRef(pc.lights).v[slot] = lgh_light_of(lgh_load(pc.sums, slot), lgh_level_of_vertex(i), v, slot);
}
