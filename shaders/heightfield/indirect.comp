#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
#extension GL_EXT_control_flow_attributes : require
// Height-field GI: indirect incident radiance SH (RGB, l <= 2 kept of order 4) per receiver from the height and radiance
// pyramids — casting sets along m azimuths, NLP bands, NLP->SH (shared/heightfield_march.h).
//   k_mode 0: store into `total` (single bounce)
//   k_mode 1: store into `bounce` and `total` (first of several bounces)
//   k_mode 2: store into `bounce` and add to `total`
#include "shared/heightfield.h"

layout(local_size_x = 8, local_size_y = 8) in;
layout(constant_id = 0) const uint k_mode = 0u;
layout(set = 0, binding = 0, scalar) readonly buffer ParamsBuf { HfParams params; };
layout(set = 0, binding = 1, scalar) readonly buffer HeightBuf { float hf_heights[]; };
layout(set = 0, binding = 2, scalar) readonly buffer RadianceBuf { vec4 hf_radiance[]; };
layout(set = 0, binding = 3, scalar) buffer TotalBuf { vec3 total[]; };
layout(set = 0, binding = 4, scalar) writeonly buffer BounceBuf { vec3 bounce[]; };

#define HF_USE_HEIGHTS 1
#define HF_USE_RADIANCE 1
#include "shared/heightfield_march.h"

void main() {
    uvec2 r = gl_GlobalInvocationID.xy;
    if (r.x >= params.rec_w || r.y >= params.rec_d) return;
    HfSh9Rgb v = hf_receiver_indirect(r.x, r.y);
    uint base = (r.y * params.rec_w + r.x) * 9u;
    [[unroll]] for (uint c = 0u; c < 9u; ++c) {
        if (k_mode != 0u) bounce[base + c] = v.c[c];
        total[base + c] = k_mode == 2u ? total[base + c] + v.c[c] : v.c[c];
    }
}
