#version 460
#extension GL_GOOGLE_include_directive : require
// lgh-bounds, step 2: reduces the block partials of bounds.comp and writes the header (lgh_init_header: L from
// the valid count, H, origin, spacings, bitmap layout, fixed-point exponents). grid_mode 1: the grid a dynamic
// update keeps (lgh_update_header: bounds grown by `margin`, exponents with headroom); grid_mode 2: the grid the
// caller gives (the box, levels and exponents of an earlier header), for a build comparable with an update.
#define LGH_HEADER_WRITE
layout(local_size_x = 256) in;
#include "lgh/common.glsl"

layout(push_constant, scalar) uniform Push {
    uint64_t count;
    uint64_t partials;
    uint capacity;
    uint groups;          // partials written by bounds.comp
    uint max_levels;      // what the storage was sized for
    float min_root_size;
    uint fixed_point;
    uint grid_mode;       // 0 fit the VPLs, 1 the update grid, 2 the given grid
    float margin;         // grid_mode 1
    vec3 grid_lo;         // grid_mode 2: the box, levels, exponents and largest flux of the given grid
    vec3 grid_hi;
    uint grid_levels;
    int grid_flux_exp;
    int grid_weight_exp;
    float grid_max_flux;
} pc;

shared vec4 s_lo[32];
shared vec4 s_hi[32];

void main() {
    Vec4Ref parts = Vec4Ref(pc.partials);
    vec3 lo = vec3(3.4e38f), hi = vec3(-3.4e38f);
    uint valid = 0u;
    float fmax = 0.0f;
    for (uint g = gl_LocalInvocationID.x; g < pc.groups; g += 256u) {
        vec4 a = parts.v[2u * g], b = parts.v[2u * g + 1u];
        lo = min(lo, a.xyz);
        valid += floatBitsToUint(a.w);
        hi = max(hi, b.xyz);
        fmax = max(fmax, b.w);
    }
    lo = subgroupMin(lo);
    hi = subgroupMax(hi);
    fmax = subgroupMax(fmax);
    valid = subgroupAdd(valid);
    if (subgroupElect()) {
        s_lo[gl_SubgroupID] = vec4(lo, uintBitsToFloat(valid));
        s_hi[gl_SubgroupID] = vec4(hi, fmax);
    }
    barrier();
    if (gl_LocalInvocationID.x == 0u) {
        vec4 a = s_lo[0], b = s_hi[0];
        uint cnt = floatBitsToUint(a.w);
        for (uint s = 1u; s < gl_NumSubgroups; ++s) {
            a.xyz = min(a.xyz, s_lo[s].xyz);
            cnt += floatBitsToUint(s_lo[s].w);
            b = max(b, s_hi[s]);
        }
        uint n = min(UintRef(pc.count).v[0], pc.capacity);
        if (pc.grid_mode == 1u) {
            hdr = lgh_update_header(a.xyz, b.xyz, n, cnt, b.w, pc.max_levels, pc.min_root_size, pc.margin);
        } else if (pc.grid_mode == 2u) {
            LghHeader h = lgh_init_header_levels(pc.grid_lo, pc.grid_hi, n, cnt, pc.grid_max_flux, pc.grid_levels,
                                                 pc.min_root_size, pc.fixed_point);
            h.flux_exp = pc.grid_flux_exp;
            h.weight_exp = pc.grid_weight_exp;
            hdr = h;
        } else {
            hdr = lgh_init_header(a.xyz, b.xyz, n, cnt, b.w, pc.max_levels, pc.min_root_size, pc.fixed_point);
        }
    }
}
