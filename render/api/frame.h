// render::api frame types: which frame to render (FrameInfo) and what comes back (FrameOutputs: the final linear
// RGBA float image, named stage outputs, per-pass GPU timings, counters). FrameRequest asks for stage outputs by
// their stable names (DESIGN.md §2: "gbuffer.normal", "direct", "vpls", "splat", "shadow.S", "ratio", ...).
// These are the types the internal renderer uses, so nothing is converted or copied on the way out.
#pragma once
#include <cstdint>

#include "ecs/schedule.h"
#include "render/frame_outputs.h"

namespace render::api {

using FrameRequest = render::FrameRequest;
using FrameOutputs = render::FrameOutputs;
using PassTiming = render::PassTiming;
using StageBuffer = render::StageBuffer;

// One frame to render: its index (0 = first; history and temporal filtering restart at 0), the scene time the
// registry was advanced to, and the output size in pixels.
struct FrameInfo {
    uint64_t index = 0;
    double time = 0.0;       // seconds of scene animation, finite
    int width = 512, height = 512;

    // The frame an ECS schedule just ran: FrameContext's index and time, at `w` x `h`.
    static FrameInfo from(const ecs::FrameContext& ctx, int w, int h) { return FrameInfo{ctx.frame, ctx.time, w, h}; }
};

// The sum of the per-pass GPU times of a frame, milliseconds.
double total_gpu_ms(const FrameOutputs& outputs);

}  // namespace render::api
