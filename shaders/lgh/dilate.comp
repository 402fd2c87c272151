#version 460
#extension GL_GOOGLE_include_directive : require
// lgh-cells, step 2: occupancy of level `level`, word by word, without atomics. Level 1: a vertex is occupied
// when one of its 8 cells is. Level l > 1: coarse vertex V is occupied when a fine vertex 2V + k,
// k in {-1,0,1}^3, is (exactly where the restriction weights are non-zero).
layout(local_size_x = 64) in;
#include "lgh/common.glsl"

layout(push_constant, scalar) uniform Push {
    uint64_t bits;
    uint level;
} pc;

uint64_t even_bits(uint64_t x) {   // bit 2j -> bit j
    x &= 0x5555555555555555UL;
    x = (x | (x >> 1)) & 0x3333333333333333UL;
    x = (x | (x >> 2)) & 0x0F0F0F0F0F0F0F0FUL;
    x = (x | (x >> 4)) & 0x00FF00FF00FF00FFUL;
    x = (x | (x >> 8)) & 0x0000FFFF0000FFFFUL;
    x = (x | (x >> 16)) & 0x00000000FFFFFFFFUL;
    return x;
}

void main() {
    uint w = linear_invocation_index();
    if (pc.level > hdr.levels) return;
    LghLevel lv = hdr.level[pc.level - 1u];
    uint rw = lv.row_words;
    if (w >= lv.res * lv.res * rw) return;
    uint row = w / rw, xw = w % rw;
    uint y = row % lv.res, z = row / lv.res;
    UintRef bits = UintRef(pc.bits);
    uint acc = 0u;
    if (pc.level == 1u) {
        // Cells share level 1's layout at word 0; cell (x, y, z) exists for coordinates <= res - 2.
        for (uint dz = 0u; dz < 2u; ++dz) {
            if (dz > z || z - dz > lv.res - 2u) continue;
            for (uint dy = 0u; dy < 2u; ++dy) {
                if (dy > y || y - dy > lv.res - 2u) continue;
                uint cw = ((z - dz) * lv.res + (y - dy)) * rw + xw;
                uint a = bits.v[cw];
                uint prev = xw > 0u ? bits.v[cw - 1u] : 0u;
                acc |= a | (a << 1u) | (prev >> 31u);
            }
        }
    } else {
        LghLevel fl = hdr.level[pc.level - 2u];
        uint frw = fl.row_words;
        uint64_t acc64 = 0UL;
        for (int dz = -1; dz <= 1; ++dz) {
            int fz = 2 * int(z) + dz;
            if (fz < 0 || fz >= int(fl.res)) continue;
            for (int dy = -1; dy <= 1; ++dy) {
                int fy = 2 * int(y) + dy;
                if (fy < 0 || fy >= int(fl.res)) continue;
                uint base = fl.word_offset + (uint(fz) * fl.res + uint(fy)) * frw;
                uint x0 = 2u * xw;
                uint w0 = x0 < frw ? bits.v[base + x0] : 0u;
                uint w1 = x0 + 1u < frw ? bits.v[base + x0 + 1u] : 0u;
                uint pm = x0 > 0u ? bits.v[base + x0 - 1u] >> 31u : 0u;
                uint nx = x0 + 2u < frw ? bits.v[base + x0 + 2u] & 1u : 0u;
                uint64_t a = uint64_t(w0) | (uint64_t(w1) << 32);
                acc64 |= a | (a << 1) | (a >> 1) | uint64_t(pm) | (uint64_t(nx) << 63);
            }
        }
        acc = uint(even_bits(acc64));
    }
    // Bits past the row's last vertex stay clear.
    uint valid = lv.res - xw * 32u;
    if (valid < 32u) acc &= (1u << valid) - 1u;
    bits.v[lv.word_offset + w] = acc;
}
