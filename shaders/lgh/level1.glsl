// lgh-level1: the raw sums of every stored level-1 vertex, without atomics. The VPLs are sorted by cell in
// parity-major order (shared::lgh_cell_key), so every occupied cell is a run of records and the runs of one
// parity class are contiguous; cells of one class share no vertex. For each class in turn (MODE 3, one
// dispatch per class), 8 invocations per cell, one per corner, walk the cell's records together (sharing each
// record's load) and add their corner's sums to that vertex (plain read-modify-write: no other invocation of
// the dispatch touches it). Every vertex thus receives its 8 cells' sums in class order 0..7, a fixed order.
// Loops stay far below llvmpipe's 65,535 iterations: a cell with more than `chunk` VPLs is "heavy" (MODE 1
// queues it), its records are summed `chunk` at a time into partials per corner (MODE 2), and its class pass
// adds the partials in chunk order. The first class to reach a vertex stores instead of adding (no clear pass:
// a vertex is 0 + c_0 + ... in the mirror's order either way).
layout(local_size_x = 64) in;
#include "lgh/sums.glsl"

layout(push_constant, scalar) uniform Push {
    uint64_t bits;
    uint64_t ranks;
    uint64_t keys;         // sorted cell keys
    uint64_t runs;         // first sorted index of each run, cells + 1 entries
    uint64_t class_first;  // first run of each parity class, 9 entries
    uint64_t records;
    uint64_t sums;
    uint64_t heavy;        // uvec4 (run, first chunk, chunks, VPLs)
    uint64_t heavy_entry;  // run -> heavy entry (heavy runs only)
    uint64_t heavy_map;    // chunk -> heavy entry
    uint64_t partials;     // 8 corners per chunk
    uint chunk;
    uint heavy_capacity;
    uint chunk_capacity;
    uint cls;              // MODE 3: the parity class
} pc;

// Adds records [b, e) to corner o's sums; the 8 invocations of a cell (one subgroup on llvmpipe) share each
// record (lgh_load_record_shared).
void accumulate(inout LghAcc acc, uint b, uint e, uint o) {
    uvec3 ob = uvec3(o & 1u, (o >> 1u) & 1u, o >> 2u);
    for (uint j = b; j < e; ++j) {
        LghRecord r = lgh_load_record_shared(pc.records, j, o);
        lgh_acc_contrib(acc, lgh_contribution(r.f, ob, r.flux, luminance(r.flux), r.normal));
    }
}

void main() {
    uint t = linear_invocation_index();
    UintRef runs = UintRef(pc.runs);
    LghAcc acc = lgh_acc_zero();
#if MODE == 1
    if (t >= hdr.cells) return;
    uint b = runs.v[t], e = runs.v[t + 1u];
    uint len = e - b;
    if (len <= pc.chunk) return;
    uint entry = atomicAdd(hdr.heavy_vertices, 1u);
    uint chunks = (len + pc.chunk - 1u) / pc.chunk;
    uint first = atomicAdd(hdr.heavy_chunks, chunks);
    if (entry < pc.heavy_capacity && first + chunks <= pc.chunk_capacity) {
        Uvec4Ref(pc.heavy).v[entry] = uvec4(t, first, chunks, len);
        UintRef(pc.heavy_entry).v[t] = entry;
        for (uint k = 0u; k < chunks; ++k) UintRef(pc.heavy_map).v[first + k] = entry;
    } else {
        atomicOr(hdr.overflow, 2u);
    }
#elif MODE == 2
    uint g = t / 8u, o = t % 8u;
    if (g >= min(hdr.heavy_chunks, pc.chunk_capacity)) return;
    uvec4 h = Uvec4Ref(pc.heavy).v[UintRef(pc.heavy_map).v[g]];
    uint b = runs.v[h.x] + (g - h.y) * pc.chunk;
    accumulate(acc, b, min(b + pc.chunk, runs.v[h.x + 1u]), o);
    lgh_store(pc.partials, 8u * g + o, acc);
#else
    UintRef cf = UintRef(pc.class_first);
    uint r = cf.v[pc.cls] + t / 8u, o = t % 8u;
    if (r >= cf.v[pc.cls + 1u]) return;
    uint b = runs.v[r], e = runs.v[r + 1u];
    if (e - b > pc.chunk) {
        uvec4 h = Uvec4Ref(pc.heavy).v[UintRef(pc.heavy_entry).v[r]];
        // (Over the chunk capacity the build is flagged as overflowed; the vertex still gets its store.)
        if (h.y + h.z <= pc.chunk_capacity)
            for (uint k = 0u; k < h.z; ++k) lgh_acc_add(acc, lgh_load(pc.partials, 8u * (h.y + k) + o));
    } else {
        accumulate(acc, b, e, o);
    }
    LghLevel lv = hdr.level[0];
    UintRef bits = UintRef(pc.bits);
    uvec3 v = lgh_cell_from_key(UintRef(pc.keys).v[b], lv.res) + uvec3(o & 1u, (o >> 1u) & 1u, o >> 2u);
    uint vi = lgh_rank(bits, UintRef(pc.ranks), lgh_level_bit(1u, v)) - hdr.cells;
    if (vi >= hdr.vertices) return;
    // The first class that reaches a vertex stores its sums (nothing clears them before); later classes add.
    // Vertex v's cell of class q is v - o_q with corner o_q = parity(v) ^ q (per axis); the cell bitmap tells
    // whether an earlier class had one.
    uint pv = (v.x & 1u) | ((v.y & 1u) << 1u) | ((v.z & 1u) << 2u);
    bool first = true;
    for (uint q = 0u; q < pc.cls; ++q) {
        uint oq = pv ^ q;
        uvec3 o3 = uvec3(oq & 1u, (oq >> 1u) & 1u, oq >> 2u);
        if (o3.x > v.x || o3.y > v.y || o3.z > v.z) continue;
        uvec3 cq = v - o3;
        if (max(cq.x, max(cq.y, cq.z)) > lv.res - 2u) continue;
        if (lgh_bit_test(bits, lgh_bit_index(cq, lv.res, lv.row_words))) {
            first = false;
            break;
        }
    }
    if (!first) {
        LghAcc s = lgh_load(pc.sums, vi);
        lgh_acc_add(s, acc);
        acc = s;
    }
    lgh_store(pc.sums, vi, acc);
#endif
}
