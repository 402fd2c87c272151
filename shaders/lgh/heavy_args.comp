#version 460
#extension GL_GOOGLE_include_directive : require
// lgh-level1: indirect dispatch arguments. WHICH 0 (before the heavy-cell queue): one invocation per run
// (slot 12) and 8 per run of each parity class (slots 13..20); WHICH 1 (after it): 8 per heavy chunk (slot 11).
layout(local_size_x = 1) in;
#include "lgh/common.glsl"

layout(push_constant, scalar) uniform Push {
    uint64_t args;
    uint64_t class_first;
    uint chunk_capacity;
    uint max_groups_x;
    uint which;
} pc;

void write_args(UintRef args, uint slot, uint threads) { lgh_write_args(args, slot, threads, pc.max_groups_x); }

void main() {
    UintRef args = UintRef(pc.args);
    if (pc.which == 0u) {
        UintRef cf = UintRef(pc.class_first);
        write_args(args, 12u, hdr.cells);
        for (uint p = 0u; p < 8u; ++p) write_args(args, 13u + p, 8u * (cf.v[p + 1u] - cf.v[p]));
    } else {
        write_args(args, 11u, 8u * min(hdr.heavy_chunks, pc.chunk_capacity));
    }
}
