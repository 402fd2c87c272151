// Small helpers the benchmarks and reports share: pass times of a rendered frame, the vpl.count setting that asks
// cornell for about N VPLs, and a strided pixel subset of an image (for brute-force references on a subset).
#pragma once
#include <cmath>
#include <string>

#include "render/frame_outputs.h"
#include "runtime/image.h"

namespace cli {

// Sum of the GPU times of the passes named `name`.
double pass_ms(const render::FrameOutputs& o, const std::string& name);
// Sum of the GPU times of every pass of the frame.
double frame_ms(const render::FrameOutputs& o);

// vpl.count asks for light-path slots; cornell's paths fill about 62 % of them (gridlight bench vpl).
inline std::string cornell_vpl_slots(double vpls) {
    return std::to_string(static_cast<long long>(std::ceil(vpls / 0.62)));
}

// Every `stride`-th pixel in x and y, as a smaller image.
rt::Image every_nth_pixel(const rt::Image& im, int stride);

}  // namespace cli
