#version 460
#extension GL_GOOGLE_include_directive : require
// lgh-update-cells (issue D1; render/lgh/update.h): the level-1 cell occupancy after some VPLs were removed and
// others added. The changed VPLs are removed[0..n_removed) then added[0..n_added) (invocation i). Per-cell VPL
// counts are dense over the level-1 cells (uint per cell, persistent), so a cell's occupancy follows its count.
//   MODE 0  every changed valid VPL adds +1 / -1 to its cell's count and to hdr.valid_vpls; flags a VPL outside
//           the root cube, a removed VPL whose cell held none, an added flux over the grid's headroom
//           (lgh/update_status.glsl)
//   MODE 1  (after 0) sets or clears each changed VPL's cell bit from the cell's final count; flags a change
//   MODE 2  one invocation: the VPL counts, and whether the grid still suits them (L or the exponents)
//   MODE 3  (after a build) the counts of all VPLs vpls[0..count) from zero
#define LGH_HEADER_WRITE
layout(local_size_x = 64) in;
#include "lgh/common.glsl"
#include "lgh/update_links.glsl"
#include "lgh/update_status.glsl"

layout(constant_id = 0) const uint MODE = 0u;
layout(push_constant, scalar) uniform Push {
    uint64_t removed;     // Vpl[n_removed] (MODE 3: every VPL)
    uint64_t added;       // Vpl[n_added]
    uint64_t counts;      // uint per level-1 cell, x fastest
    uint64_t bits;
    uint64_t state;       // the status buffer
    uint n_removed;       // MODE 3: the VPL count
    uint n_added;
    uint vpl_count;       // MODE 2: VPLs read after the change (valid or not)
    uint max_valid;       // the exponents hold sums of this many VPLs ...
    float max_flux;       // ... of flux up to this
    uint max_levels;      // what the storage holds
    uint paired;          // added[i] replaces removed[i]: a pair within one cell changes no count (MODE 0, 1)
    uint64_t count_word;  // MODE 2: when not 0, vpl_count is min(this word, count_capacity) (the GPU's count)
    uint count_capacity;
} pc;

bool inside_root(vec3 p) {
    vec3 q = (p - hdr.origin) * hdr.inv_h1;
    float top = float(hdr.level[0].res - 1u);
    return all(greaterThanEqual(q, vec3(0.0f))) && all(lessThanEqual(q, vec3(top)));
}

void main() {
    UintRef state = UintRef(pc.state);
    if (MODE == 2u) {
        uint valid = hdr.valid_vpls;
        uint n = pc.count_word != 0UL ? min(UintRef(pc.count_word).v[0], pc.count_capacity) : pc.vpl_count;
        hdr.vpl_count = n;
        hdr.invalid_vpls = n - valid;
        uint levels = min(lgh_level_count(valid), max(pc.max_levels, 1u));
        if (levels > hdr.levels || levels + 2u <= hdr.levels || valid > pc.max_valid) atomicOr(state.v[k_status_word], k_status_grid_refused);
        return;
    }
    uint i = linear_invocation_index();
    bool removal = i < pc.n_removed;
    if (MODE == 3u) {
        if (i >= min(pc.n_removed, hdr.vpl_count)) return;
    } else if (i >= pc.n_removed + pc.n_added) {
        return;
    }
    Vpl v = lgh_changed_vpl(pc.removed, pc.added, pc.n_removed, i);
    if (!lgh_vpl_valid(v.position, v.flux)) return;
    if (MODE != 3u && pc.paired != 0u) {   // the pair's other VPL: same valid cell, nothing to count
        Vpl w = lgh_changed_vpl(pc.removed, pc.added, pc.n_removed, lgh_partner_entry(i, pc.n_removed));
        vec3 fv, fw;
        if (lgh_vpl_valid(w.position, w.flux) && inside_root(v.position) && inside_root(w.position) &&
            lgh_locate(v.position, hdr.origin, hdr.inv_h1, hdr.level[0].res, fv) ==
                lgh_locate(w.position, hdr.origin, hdr.inv_h1, hdr.level[0].res, fw)) {
            if (!removal && MODE == 0u && max(v.flux.x, max(v.flux.y, v.flux.z)) > pc.max_flux) atomicOr(state.v[k_status_word], k_status_grid_refused);
            return;
        }
    }
    if (!inside_root(v.position)) {
        atomicOr(state.v[k_status_word], k_status_outside_root);
        return;
    }
    LghLevel l1 = hdr.level[0];
    vec3 f;
    uvec3 c = lgh_locate(v.position, hdr.origin, hdr.inv_h1, l1.res, f);
    UintRef counts = UintRef(pc.counts);
    uint ci = lgh_cell1_index(c);
    if (MODE == 3u) {
        atomicAdd(counts.v[ci], 1u);
    } else if (MODE == 0u) {
        if (removal) {
            if (atomicAdd(counts.v[ci], 0xffffffffu) == 0u) atomicOr(state.v[k_status_word], k_status_unknown_removal);
        } else {
            if (max(v.flux.x, max(v.flux.y, v.flux.z)) > pc.max_flux) atomicOr(state.v[k_status_word], k_status_grid_refused);
            atomicAdd(counts.v[ci], 1u);
        }
        // The valid count changes by one per counted VPL: one atomic per subgroup, not one per VPL on one word.
        uint delta = subgroupAdd(removal ? 0xffffffffu : 1u);
        if (subgroupElect()) atomicAdd(hdr.valid_vpls, delta);
    } else {
        uint bit = lgh_bit_index(c, l1.res, l1.row_words);
        uint m = 1u << (bit & 31u);
        UintRef bits = UintRef(pc.bits);
        // Every invocation of one cell reads the same final count, so they all agree on its bit.
        uint old = counts.v[ci] > 0u ? atomicOr(bits.v[bit >> 5u], m) : atomicAnd(bits.v[bit >> 5u], ~m);
        if (((old & m) != 0u) != (counts.v[ci] > 0u)) atomicOr(state.v[k_status_word], k_status_layout_changed);
    }
}
