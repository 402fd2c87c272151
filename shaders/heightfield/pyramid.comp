#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
#extension GL_EXT_control_flow_attributes : require
// Height-field GI: one level of a pyramid (heights: 1 channel; radiance: 4) as the 2x2 box average of the level
// below (clamped at odd edges: the last row/column averages with itself). All levels live in one buffer.
#include "shared/heightfield.h"

layout(local_size_x = 8, local_size_y = 8) in;
layout(constant_id = 0) const uint k_channels = 1u;
layout(set = 0, binding = 0, scalar) buffer Pyramid { float values[]; };
layout(push_constant) uniform Push {
    uint src_offset;   // in entries (of k_channels floats)
    uint src_w;
    uint src_d;
    uint dst_offset;
    uint dst_w;
    uint dst_d;
} pc;

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (p.x >= pc.dst_w || p.y >= pc.dst_d) return;
    uint x0 = min(2u * p.x, pc.src_w - 1u), x1 = min(2u * p.x + 1u, pc.src_w - 1u);
    uint y0 = min(2u * p.y, pc.src_d - 1u), y1 = min(2u * p.y + 1u, pc.src_d - 1u);
    uint a = pc.src_offset + y0 * pc.src_w + x0, b = pc.src_offset + y0 * pc.src_w + x1;
    uint c = pc.src_offset + y1 * pc.src_w + x0, d = pc.src_offset + y1 * pc.src_w + x1;
    uint o = pc.dst_offset + p.y * pc.dst_w + p.x;
    [[unroll]] for (uint k = 0u; k < k_channels; ++k) {
        values[o * k_channels + k] = hf_box4(values[a * k_channels + k], values[b * k_channels + k],
                                             values[c * k_channels + k], values[d * k_channels + k]);
    }
}
