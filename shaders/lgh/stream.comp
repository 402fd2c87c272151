#version 460
#extension GL_GOOGLE_include_directive : require
// Benchmark reference (bench lgh-build): reads every VPL once and writes one float per VPL.
layout(local_size_x = 64) in;
#include "lgh/common.glsl"

layout(push_constant, scalar) uniform Push {
    uint64_t vpls;
    uint64_t out_;
    uint n;
} pc;

void main() {
    uint i = linear_invocation_index();
    if (i >= pc.n) return;
    Vpl v = VplRef(pc.vpls).v[i];
    FloatRef(pc.out_).v[i] = dot(v.position, v.normal) + dot(v.flux, vec3(1.0f)) + float(v.slot ^ v.emitter ^ v.pad0);
}
