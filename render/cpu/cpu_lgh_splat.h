// The CPU mirror of the LGH splat (render/passes/lgh_splat.h): per pixel, the same blended sum over the grid
// lights (and the raw VPLs when lgh.min_level = 0) through the same shared math (shaders/shared/lgh_splat.h),
// each level's lights found by a range query (a uniform grid of cells the size of the level's support), the top
// level's all of them.
#pragma once
#include <span>
#include <vector>

#include "render/cpu/cpu_renderer.h"
#include "runtime/image.h"
#include "shared/lgh.h"
#include "shared/lgh_splat.h"
#include "shared/vpl.h"

namespace render::cpu {

// `params.h1` and `params.top_level` come from the hierarchy's header (level[0].spacing, levels).
shared::SplatParams splat_params(const shared::LghHeader& header, float alpha, uint32_t min_level, float eps);

// The unshadowed indirect light ("indirect.unshadowed") at the G-buffer's receivers. `vpls` are read only when
// params.min_level = 0. With `blended`, its r channel counts the lights that add light at each pixel (the GPU's
// overdraw counter).
rt::Image cpu_lgh_splat(const GBufferImages& g, std::span<const shared::GridLight> lights,
                        std::span<const shared::Vpl> vpls, const shared::SplatParams& params,
                        rt::Image* blended = nullptr);

}  // namespace render::cpu
