// What one rendered frame hands back, on either path (GPU frame graph or CPU mirror): the final linear image,
// every stage output that was asked for by its stable name (DESIGN.md §2), per-pass timings and counters.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "runtime/image.h"

namespace render {

// Per-pass time: GPU timestamps on the GPU path, wall clock on the CPU path.
struct PassTiming {
    std::string name;
    double gpu_ms = 0.0;
};

// A buffer stage output (e.g. "vpls"), raw bytes in the layout of the matching shared struct.
struct StageBuffer {
    std::vector<uint8_t> bytes;
    uint64_t count = 0;    // elements
};

struct FrameOutputs {
    rt::Image final;                                  // linear radiance, RGBA
    std::map<std::string, rt::Image> images;          // exported image stages, by name
    std::map<std::string, StageBuffer> buffers;       // exported buffer stages, by name
    std::vector<PassTiming> passes;                   // in execution order
    std::string timing_source;                        // how the pass times were measured
    std::vector<std::string> culled;                  // passes left out this frame
    std::vector<std::string> imported;                // persistent resources reused instead of rebuilt
    std::map<std::string, double> counters;           // VPLs, grid lights per level, overdraw, shadow rays, ...
    std::string plan;                                 // the compiled frame plan as text
};

// What the caller wants back beyond the final image.
struct FrameRequest {
    std::vector<std::string> exports;   // stage names ("gbuffer.normal", "direct", "vpls", ...)
    bool progress = false;              // progress bars for long CPU work (the path tracer)
    bool stats = false;                 // also measure what costs extra to measure (the splat's overdraw)
    std::string reference_cache;        // folder for converged path-traced references ("" = no cache)
    bool want(const std::string& name) const;
};

}  // namespace render
