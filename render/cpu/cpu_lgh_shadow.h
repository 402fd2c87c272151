// The CPU mirror of shadowed LGH light (render/passes/lgh_shadow.h, lgh_splat.h): the same candidates and race
// keys per pixel and sub-sample (so the same winners), the same shadow rays through Embree, the same à-trous
// filter, through the shared math of shaders/shared/lgh_shadow.h. Each stage can take the GPU's previous output.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "render/cpu/cpu_renderer.h"
#include "runtime/image.h"
#include "shared/lgh.h"
#include "shared/lgh_shadow.h"

namespace render::cpu {

class RayScene;

// Per pixel and sub-sample (pixel * k + m): the winner's slot (race key bits << 32 | light id, ~0 when no light
// took part) and Σf.
struct ShadowSelection {
    uint32_t samples = 0;
    std::vector<uint64_t> slots;
    std::vector<float> sums;
};

// With an interleave layout of n > 1, `g` is the de-interleaved G-buffer, the slots are per de-interleaved pixel,
// each pixel's candidates are its tile's lights (x n^2) and the hash takes the pixel's screen index.
ShadowSelection cpu_shadow_select(const GBufferImages& g, std::span<const shared::GridLight> lights,
                                  const shared::SplatParams& sp, const shared::ShadowParams& shp,
                                  const shared::InterleaveLayout* interleave = nullptr);

struct ShadowTrace {
    rt::Image s, u;
};
ShadowTrace cpu_shadow_trace(const GBufferImages& g, std::span<const shared::GridLight> lights,
                             const ShadowSelection& sel, const shared::SplatParams& sp,
                             const shared::ShadowParams& shp, const RayScene& rays, float ray_epsilon,
                             const shared::InterleaveLayout* interleave = nullptr);

// splat x R after `steps` à-trous steps over S and U (the GPU's k_shadow_denoise_steps by default).
rt::Image cpu_shadow_denoise(const GBufferImages& g, const rt::Image& splat, const ShadowTrace& su, uint32_t steps);

}  // namespace render::cpu
