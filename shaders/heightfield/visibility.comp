#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
#extension GL_EXT_control_flow_attributes : require
// Height-field GI: visibility SH (order 4) per receiver from the height pyramid — m azimuths, multi-resolution
// samples, running-maximum horizon, NLP step function, NLP->SH (shared/heightfield_march.h) — times the
// environment (SH product, l <= 2 kept: 9 RGB per receiver). Loop trip count per invocation: azimuths x samples
// <= k_hf_max_march_steps.
#include "shared/heightfield.h"

layout(local_size_x = 8, local_size_y = 8) in;
layout(constant_id = 0) const bool k_key = false;  // also the key light's restricted swath
layout(set = 0, binding = 0, scalar) readonly buffer ParamsBuf { HfParams params; };
layout(set = 0, binding = 1, scalar) readonly buffer HeightBuf { float hf_heights[]; };
layout(set = 0, binding = 2, scalar) writeonly buffer SkyBuf { vec3 hf_sky_out[]; };
layout(set = 0, binding = 3, scalar) writeonly buffer KeyBuf { vec3 hf_key_out[]; };

#define HF_USE_HEIGHTS 1
#include "shared/heightfield_march.h"

void main() {
    uvec2 r = gl_GlobalInvocationID.xy;
    if (r.x >= params.rec_w || r.y >= params.rec_d) return;
    HfSh9Rgb sky = hf_sky_product(hf_receiver_visibility(r.x, r.y));
    uint base = (r.y * params.rec_w + r.x) * 9u;
    [[unroll]] for (uint c = 0u; c < 9u; ++c) hf_sky_out[base + c] = sky.c[c];
    if (k_key) {
        HfSh9Rgb key = hf_receiver_key(r.x, r.y);
        [[unroll]] for (uint c = 0u; c < 9u; ++c) hf_key_out[base + c] = key.c[c];
    }
}
