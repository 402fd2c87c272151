#version 460
#extension GL_GOOGLE_include_directive : require
// lgh-bounds, step 1: each workgroup reduces a block of VPLs to (min position, valid count) and (max position,
// largest flux component) of its valid VPLs (lgh_vpl_valid); params.comp reduces the blocks.
layout(local_size_x = 256) in;
#include "lgh/common.glsl"

layout(push_constant, scalar) uniform Push {
    uint64_t vpls;        // Vpl[capacity]
    uint64_t count;       // the count word
    uint64_t partials;    // vec4[2 * groups]
    uint capacity;
    uint per_thread;      // VPLs per invocation (block = 256 * per_thread)
} pc;

shared vec4 s_lo[32];
shared vec4 s_hi[32];

void main() {
    uint n = min(UintRef(pc.count).v[0], pc.capacity);
    uint group = gl_WorkGroupID.x + gl_WorkGroupID.y * gl_NumWorkGroups.x;
    uint base = group * 256u * pc.per_thread + gl_LocalInvocationID.x;
    vec3 lo = vec3(3.4e38f), hi = vec3(-3.4e38f);
    uint valid = 0u;
    float fmax = 0.0f;
    VplRef vpls = VplRef(pc.vpls);
    for (uint k = 0u; k < pc.per_thread; ++k) {
        uint i = base + k * 256u;
        if (i >= n) break;
        Vpl v = vpls.v[i];
        if (!lgh_vpl_valid(v.position, v.flux)) continue;
        lo = min(lo, v.position);
        hi = max(hi, v.position);
        fmax = max(fmax, max(v.flux.x, max(v.flux.y, v.flux.z)));
        valid += 1u;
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
        Vec4Ref out_ = Vec4Ref(pc.partials);
        out_.v[2u * group] = vec4(a.xyz, uintBitsToFloat(cnt));
        out_.v[2u * group + 1u] = b;
    }
}
