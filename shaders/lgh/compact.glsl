// lgh-compact: MODE 0 flags the stored vertices that become grid lights (weight > 0 and some intensity);
// after an exclusive scan of the flags, MODE 1 writes their GridLights, all levels into one instance buffer
// in storage order (level by level, x fastest within a level).
layout(local_size_x = 64) in;
#include "lgh/sums.glsl"

layout(push_constant, scalar) uniform Push {
    uint64_t keys;
    uint64_t sums;
    uint64_t flags;      // MODE 0: flags; MODE 1: their exclusive scan (hdr.vertices + 1 entries)
    uint64_t lights;
    uint capacity;
} pc;

void main() {
    uint i = linear_invocation_index();
#if MODE == 0
    if (i >= hdr.vertices) return;   // (the exclusive scan's entries up to hdr.vertices read no flag past it)
    UintRef(pc.flags).v[i] = lgh_emit_at(pc.sums, i) ? 1u : 0u;
#else
    if (i >= hdr.vertices) return;
    UintRef prefix = UintRef(pc.flags);
    uint slot = prefix.v[i];
    if (prefix.v[i + 1u] == slot) return;
    uvec3 v = lgh_unpack_vertex(UintRef(pc.keys).v[i]);
    LightRef(pc.lights).v[slot] = lgh_light_of(lgh_load(pc.sums, i), lgh_level_of_vertex(i), v, i);
#endif
}
