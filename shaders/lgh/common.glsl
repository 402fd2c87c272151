// Shared by the LGH build shaders: extensions, buffer-reference types and the header binding. Every array is
// reached through a 64-bit device address from the push constants (buffer references), so per-VPL arrays of
// 10M VPLs (480 MB) are not bound by maxStorageBufferRange (128 MiB on lavapipe); the header is binding 0.
// Include it first, right after #version and the shader's `layout(local_size_x = ...) in;`: the workgroup
// size must be declared BEFORE this file, because glslang folds gl_WorkGroupSize to (1, 1, 1) in any function
// parsed before the declaration, so linear_invocation_index() (shared/dispatch.glsl) would drop the factor 64
// on the y row of a folded dispatch and skip every element past 65 x 65,535 (> 4.26M VPLs; the 10M build's
// "heavy-cell queue overflowed"; tests/unit/lgh/lgh_large_test.cpp builds past that size).
#ifndef LGH_COMMON_GLSL
#define LGH_COMMON_GLSL
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_scalar_block_layout : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#extension GL_KHR_shader_subgroup_ballot : require
#extension GL_EXT_control_flow_attributes : require

#include "shared/dispatch.glsl"
#include "shared/lgh.h"
#include "shared/vpl.h"

// A VPL prepared for the level-1 gather, in cell order: position inside its level-1 cell, flux, normal.
struct LghRecord {
    vec3 f;
    vec3 flux;
    vec3 normal;
};

layout(buffer_reference, scalar, buffer_reference_align = 4) buffer UintRef { uint v[]; };
layout(buffer_reference, scalar, buffer_reference_align = 4) buffer FloatRef { float v[]; };
layout(buffer_reference, scalar, buffer_reference_align = 8) buffer Int64Ref { int64_t v[]; };
layout(buffer_reference, scalar, buffer_reference_align = 4) buffer Uvec4Ref { uvec4 v[]; };
layout(buffer_reference, scalar, buffer_reference_align = 4) buffer Vec4Ref { vec4 v[]; };
layout(buffer_reference, scalar, buffer_reference_align = 8) buffer I64vec4Ref { i64vec4 v[]; };
layout(buffer_reference, scalar, buffer_reference_align = 4) buffer VplRef { Vpl v[]; };
layout(buffer_reference, scalar, buffer_reference_align = 4) buffer RecordRef { LghRecord v[]; };
layout(buffer_reference, scalar, buffer_reference_align = 4) buffer LightRef { GridLight v[]; };

// Indirect dispatch arguments at `slot` of args (uvec3 per slot) for `threads` invocations in groups of 64,
// folded into y past max_groups_x groups (linear_invocation_index() unfolds them).
void lgh_write_args(UintRef args, uint slot, uint threads, uint max_groups_x) {
    uint groups = (threads + 63u) / 64u;
    uint gx = min(groups, max_groups_x);
    args.v[3u * slot] = gx;
    args.v[3u * slot + 1u] = gx == 0u ? 1u : (groups + gx - 1u) / gx;
    args.v[3u * slot + 2u] = 1u;
}

// Shaders that only read the header see it as a uniform buffer: llvmpipe loads a uniform-offset uniform once
// and broadcasts it, where every storage-buffer load is repeated per invocation.
#ifdef LGH_HEADER_WRITE
layout(set = 0, binding = 0, scalar) buffer HeaderBlock { LghHeader hdr; };
#else
layout(set = 0, binding = 0, scalar) uniform HeaderBlock { LghHeader hdr; };
#endif

// Record j of the sorted VPLs for the 8 invocations (corners) of one cell, which share it. With 8-wide
// subgroups, each invocation loads one of its first 8 floats and invocation 0 also the 9th; subgroup
// broadcasts hand every invocation all 9 (one load per invocation instead of 9; on llvmpipe a load costs per
// invocation, whatever the address). The caller's 8 invocations are exactly one subgroup, in uniform control
// flow; elsewhere each invocation loads the record itself.
LghRecord lgh_load_record_shared(uint64_t records, uint j, uint lane) {
    LghRecord r;
    if (gl_SubgroupSize == 8u) {
        FloatRef f = FloatRef(records);
        float x = f.v[9u * j + lane];
        float y = lane == 0u ? f.v[9u * j + 8u] : 0.0f;
        r.f = vec3(subgroupBroadcast(x, 0u), subgroupBroadcast(x, 1u), subgroupBroadcast(x, 2u));
        r.flux = vec3(subgroupBroadcast(x, 3u), subgroupBroadcast(x, 4u), subgroupBroadcast(x, 5u));
        r.normal = vec3(subgroupBroadcast(x, 6u), subgroupBroadcast(x, 7u), subgroupBroadcast(y, 0u));
    } else {
        r = RecordRef(records).v[j];
    }
    return r;
}

// Occupancy bitmap (concatenated: level-1 cells, then the vertices of levels 1..L) and its exclusive prefix
// popcount: rank(bit) = set bits before it. A vertex's storage index is rank - hdr.cells.
bool lgh_bit_test(UintRef bits, uint bit) { return (bits.v[bit >> 5u] & (1u << (bit & 31u))) != 0u; }
uint lgh_rank(UintRef bits, UintRef ranks, uint bit) {
    uint w = bit >> 5u;
    return ranks.v[w] + bitCount(bits.v[w] & ((1u << (bit & 31u)) - 1u));
}

// Global bit of vertex v of level `level` (1-based).
uint lgh_level_bit(uint level, uvec3 v) {
    LghLevel lv = hdr.level[level - 1u];
    return lv.word_offset * 32u + lgh_bit_index(v, lv.res, lv.row_words);
}

// The level (1-based) of stored vertex i: levels' vertices are stored one level after the other.
uint lgh_level_of_vertex(uint i) {
    uint l = 1u;
    while (l < hdr.levels && i >= hdr.level[l - 1u].first + hdr.level[l - 1u].count) ++l;
    return l;
}
#endif
