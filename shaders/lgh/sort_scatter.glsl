// lgh-sort, radix pass step 2 (stable): each lane walks its contiguous sub-range of the tile in order and
// writes every key to offsets[digit][tile] + (earlier keys of that digit in the tile), with its value. With
// INVERSE (the last pass) it writes the inverse permutation instead, vals_out[value] = position, so that
// records.comp reads the VPLs in their own order (random reads of VPLs cost ~10x sequential ones on lavapipe).
layout(constant_id = 0) const uint MAX_BINS = 256u;   // shared memory: 8 x MAX_BINS x 4 bytes
layout(local_size_x = 8) in;
layout(push_constant, scalar) uniform Push {
    uint64_t keys_in;
    uint64_t vals_in;
    uint64_t offsets;    // scanned counts
    uint64_t keys_out;
    uint64_t vals_out;
    uint n;
    uint tile;
    uint tiles;
    uint shift;
    uint bins;
    uint identity;       // the first pass: values are the slots themselves (vals_in is not read)
} pc;

shared uint s_next[8][MAX_BINS];

void main() {
    uint lane = gl_LocalInvocationID.x;
    uint t = gl_WorkGroupID.x + gl_WorkGroupID.y * gl_NumWorkGroups.x;
    uint sub = pc.tile / 8u;
    uint begin = t * pc.tile + lane * sub;
    uint end = min(begin + sub, pc.n);
    UintRef keys = UintRef(pc.keys_in);
    uint mask = pc.bins - 1u;
    for (uint d = 0u; d < pc.bins; ++d) s_next[lane][d] = 0u;
    for (uint i = begin; i < end; ++i) s_next[lane][(keys.v[i] >> pc.shift) & mask] += 1u;
    barrier();
    UintRef offsets = UintRef(pc.offsets);
    for (uint d = lane; d < pc.bins; d += 8u) {
        uint run = offsets.v[d * pc.tiles + t];
        for (uint l = 0u; l < 8u; ++l) {
            uint c = s_next[l][d];
            s_next[l][d] = run;
            run += c;
        }
    }
    barrier();
    UintRef vals = UintRef(pc.vals_in);
    UintRef kout = UintRef(pc.keys_out);
    UintRef vout = UintRef(pc.vals_out);
    for (uint i = begin; i < end; ++i) {
        uint key = keys.v[i];
        uint d = (key >> pc.shift) & mask;
        uint pos = s_next[lane][d];
        s_next[lane][d] = pos + 1u;
        kout.v[pos] = key;
        uint val = pc.identity != 0u ? i : vals.v[i];
#if INVERSE
        vout.v[val] = pos;
#else
        vout.v[pos] = val;
#endif
    }
}
