#version 460
#extension GL_GOOGLE_include_directive : require
// lgh-cells, step 3 (after the ranks): occupied cells, each level's stored-vertex range (clamped to the
// storage capacity; the overflow is flagged) and the indirect dispatch arguments of the per-level passes.
#define LGH_HEADER_WRITE
layout(local_size_x = 1) in;
#include "lgh/common.glsl"

layout(push_constant, scalar) uniform Push {
    uint64_t ranks;
    uint64_t args;       // uvec3 per level (64-wide groups), then one for all vertices
    uint capacity;       // vertices the storage holds
    uint max_groups_x;
} pc;

void write_args(UintRef args, uint slot, uint threads) { lgh_write_args(args, slot, threads, pc.max_groups_x); }

void main() {
    UintRef ranks = UintRef(pc.ranks);
    UintRef args = UintRef(pc.args);
    uint cells = ranks.v[hdr.cell_words];
    hdr.cells = cells;
    uint required = ranks.v[hdr.total_words] - cells;
    hdr.required_vertices = required;
    hdr.vertices = min(required, pc.capacity);
    hdr.overflow = required > pc.capacity ? 1u : 0u;
    for (uint l = 1u; l <= k_lgh_max_levels; ++l) {
        uint first = 0u, count = 0u;
        if (l <= hdr.levels) {
            LghLevel lv = hdr.level[l - 1u];
            uint a = ranks.v[lv.word_offset] - cells;
            uint b = ranks.v[lv.word_offset + lgh_level_words(lv.res)] - cells;
            first = min(a, pc.capacity);
            count = min(b, pc.capacity) - first;
        }
        hdr.level[l - 1u].first = first;
        hdr.level[l - 1u].count = count;
        write_args(args, l - 1u, count);
    }
    write_args(args, k_lgh_max_levels, hdr.vertices);
    // The compaction's scan of hdr.vertices + 1 flags (render/lgh/gpu_steps.h: k_args_vertex_scan), 2048 per group.
    write_args(args, 21u, (hdr.vertices + 2048u) / 2048u * 64u);
}
