#version 460
#extension GL_GOOGLE_include_directive : require
// lgh-cells, step 4 (after the scan of the run flags): the run list in sorted order, runs[r] = first sorted
// index of run r and runs[cells] = the valid VPLs; class_first[p] = first run of parity class p (runs of a
// class are contiguous: the keys are parity-major), class_first[8] = cells.
layout(local_size_x = 64) in;
#include "lgh/common.glsl"

layout(push_constant, scalar) uniform Push {
    uint64_t keys;
    uint64_t scan;       // exclusive scan of the run flags, n + 1 entries
    uint64_t runs;       // uint[cells + 1]
    uint64_t class_first;// uint[9]
    uint n;
    uint sentinel;
} pc;

void main() {
    uint j = linear_invocation_index();
    if (j >= pc.n) return;
    UintRef keys = UintRef(pc.keys);
    uint key = keys.v[j];
    if (key >= pc.sentinel) return;
    UintRef scan = UintRef(pc.scan);
    UintRef runs = UintRef(pc.runs);
    UintRef cf = UintRef(pc.class_first);
    uint res = hdr.level[0].res;
    uint p = lgh_key_class(key, res);
    if (j + 1u == pc.n || keys.v[j + 1u] >= pc.sentinel) {
        uint cells = scan.v[j + 1u];
        runs.v[cells] = j + 1u;
        for (uint q = p + 1u; q <= 8u; ++q) cf.v[q] = cells;
    }
    if (j > 0u && keys.v[j - 1u] == key) return;
    uint r = scan.v[j];
    runs.v[r] = j;
    uint prev = j == 0u ? 0u : lgh_key_class(keys.v[j - 1u], res) + 1u;
    for (uint q = prev; q <= p; ++q) cf.v[q] = r;
}
