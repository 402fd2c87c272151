// The CPU mirror of interleaved sampling (render/passes/interleave.h): the same de-interleaved layout, the same
// re-interleave and the same geometry-aware filter, through shaders/shared/lgh_splat.h. The light partition is in
// cpu_lgh_splat / cpu_shadow_select (their `interleave` argument).
#pragma once
#include <vector>

#include "render/cpu/cpu_renderer.h"
#include "runtime/image.h"
#include "shared/lgh_splat.h"

namespace render::cpu {

// An image in the de-interleaved layout (n ceil(W/n) x n ceil(H/n)); the padding is 0.
rt::Image cpu_deinterleave(const rt::Image& screen, const shared::InterleaveLayout& layout);
// The G-buffer (ids, position, normal, albedo, emission, motion) de-interleaved.
GBufferImages cpu_deinterleave(const GBufferImages& g, const shared::InterleaveLayout& layout);
// A de-interleaved image back in screen order.
rt::Image cpu_reinterleave(const rt::Image& tiles, const shared::InterleaveLayout& layout);

// The geometry-aware separable filter over screen images (rows, then columns), the same weights for all of them.
std::vector<rt::Image> cpu_interleave_filter(const GBufferImages& g, const std::vector<const rt::Image*>& images,
                                             float depth_threshold, float normal_threshold);

}  // namespace render::cpu
