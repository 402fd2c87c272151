#version 460
#extension GL_GOOGLE_include_directive : require
// lgh-cells, step 5: the key (packed grid coordinates) of every stored vertex, in storage order: levels 1..L,
// each in bitmap order (x fastest), so a vertex's storage index is its rank.
layout(local_size_x = 64) in;
#include "lgh/common.glsl"

layout(push_constant, scalar) uniform Push {
    uint64_t bits;
    uint64_t ranks;
    uint64_t keys;
    uint64_t kept_header;   // when not 0: the header, bitmap and ranks of the layout `keys` holds (the dynamic
    uint64_t kept_bits;     // update's layout before the change); a word with the same bits at the same vertex
    uint64_t kept_ranks;    // index already has its keys
    uint words;          // total words the host sized for
    uint capacity;
} pc;

layout(buffer_reference, scalar, buffer_reference_align = 4) buffer HeaderRef { LghHeader h; };

void main() {
    uint w = hdr.cell_words + linear_invocation_index();
    if (w >= hdr.total_words) return;
    uint word = UintRef(pc.bits).v[w];
    if (word == 0u) return;
    uint l = 1u;
    while (l < hdr.levels && w >= hdr.level[l].word_offset) ++l;
    LghLevel lv = hdr.level[l - 1u];
    uint local = w - lv.word_offset;
    uint row = local / lv.row_words, xw = local % lv.row_words;
    uint y = row % lv.res, z = row / lv.res;
    uint idx = UintRef(pc.ranks).v[w] - hdr.cells;
    if (pc.kept_header != 0UL && UintRef(pc.kept_bits).v[w] == word &&
        UintRef(pc.kept_ranks).v[w] - HeaderRef(pc.kept_header).h.cells == idx &&
        idx + uint(bitCount(word)) <= HeaderRef(pc.kept_header).h.vertices)
        return;
    UintRef keys = UintRef(pc.keys);
    while (word != 0u) {
        uint b = uint(findLSB(word));
        word &= word - 1u;
        if (idx < pc.capacity) keys.v[idx] = lgh_pack_vertex(uvec3(xw * 32u + b, y, z));
        ++idx;
    }
}
