#version 460
#extension GL_GOOGLE_include_directive : require
// lgh-update-slots (issue D1): where the vertices of the new layout keep their sums and lights (the old
// layout's slots are those of pc.old_slots, or its vertex indices when it is a build's: pc.first).
//   MODE 0  thread = one word of the vertex bitmap (all levels): a vertex only the old word holds is gone, its slot
//           gets an empty light (shared lgh_empty_light, which the splat skips) and goes on the free-slot list
//   MODE 1  (after 0) thread = a stored vertex of the new layout: one the old bitmap holds keeps its slot; a new
//           one takes a free slot, else the next one never handed out, and zero sums there
// Nothing of the sums is moved. Slots handed out = stored vertices + free ones, so none runs out unless the new
// layout overflows the storage too (void, rebuilt); k_status_slots_full and a clamped slot guard the bounds anyway.
// Fixed point only.
layout(local_size_x = 64) in;
#define LGH_FIXED 1
#include "lgh/common.glsl"
#include "lgh/sums.glsl"
#include "lgh/update_status.glsl"

layout(constant_id = 0) const uint MODE = 0u;
layout(push_constant, scalar) uniform Push {
    uint64_t old_header;  // LghHeader before the change
    uint64_t old_bits;    // the old bitmap and ranks
    uint64_t old_ranks;
    uint64_t old_slots;   // the old layout's slots (not read with pc.first)
    uint64_t bits;        // the new layout's bitmap
    uint64_t keys;        // the new layout's keys
    uint64_t slots;       // written
    uint64_t sums;
    uint64_t lights;
    uint64_t status;      // lgh/update_status.glsl
    uint64_t free_slots;  // uint per slot of the storage: the free-slot list (its length: the status buffer's)
    uint capacity;        // vertex slots of the storage
    uint first;           // 1: the old layout is a build's (vertex i at slot i)
} pc;

layout(buffer_reference, scalar, buffer_reference_align = 4) buffer HeaderRef { LghHeader h; };

uint old_slot(uint oi) { return pc.first != 0u ? oi : UintRef(pc.old_slots).v[oi]; }

void main() {
    UintRef status = UintRef(pc.status);
    UintRef free_slots = UintRef(pc.free_slots);
    uint cells0 = HeaderRef(pc.old_header).h.cells;
    if (MODE == 0u) {
        uint w = hdr.cell_words + linear_invocation_index();
        if (w >= hdr.total_words) return;
        uint ow = UintRef(pc.old_bits).v[w];
        uint gone = ow & ~UintRef(pc.bits).v[w];
        if (gone == 0u) return;
        uint o0 = UintRef(pc.old_ranks).v[w] - cells0;
        uint old_vertices = HeaderRef(pc.old_header).h.vertices;
        uint l = 1u;
        while (l < hdr.levels && w >= hdr.level[l].word_offset) ++l;
        while (gone != 0u) {
            uint b = uint(findLSB(gone));
            gone &= gone - 1u;
            uint oi = o0 + uint(bitCount(ow & ((1u << b) - 1u)));
            if (oi >= old_vertices) break;
            uint slot = old_slot(oi);
            LightRef(pc.lights).v[slot] = lgh_empty_light(l, slot);
            free_slots.v[atomicAdd(status.v[k_status_free], 1u)] = slot;
        }
        return;
    }
    uint i = linear_invocation_index();
    if (i >= hdr.vertices) return;   // (clamped to the capacity when the layout overflowed: void, rebuilt)
    // Same grid before and after: a vertex's bit is the same in both bitmaps.
    uint bit = lgh_level_bit(lgh_level_of_vertex(i), lgh_unpack_vertex(UintRef(pc.keys).v[i]));
    UintRef old_bits = UintRef(pc.old_bits);
    uint slot;
    if (lgh_bit_test(old_bits, bit)) {
        slot = old_slot(lgh_rank(old_bits, UintRef(pc.old_ranks), bit) - cells0);
    } else {
        int listed = int(atomicAdd(status.v[k_status_free], 0xffffffffu));   // take the last free slot
        if (listed > 0) {
            slot = free_slots.v[listed - 1];
        } else {
            slot = atomicAdd(status.v[k_status_slots_used], 1u);
            if (slot >= pc.capacity) {
                atomicOr(status.v[k_status_word], k_status_slots_full);
                slot = pc.capacity - 1u;
            }
        }
        lgh_store(pc.sums, slot, lgh_fixed_zero());
    }
    UintRef(pc.slots).v[i] = slot;
}
