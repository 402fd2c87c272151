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
//
// With an interleave layout of n > 1 (render/cpu/cpu_interleave.h), `g` is the de-interleaved G-buffer and the
// result the de-interleaved splat: each pixel sums only its tile's lights (light j of a level in tile j mod n^2),
// each x n^2.
rt::Image cpu_lgh_splat(const GBufferImages& g, std::span<const shared::GridLight> lights,
                        std::span<const shared::Vpl> vpls, const shared::SplatParams& params,
                        rt::Image* blended = nullptr, const shared::InterleaveLayout* interleave = nullptr);

// The tile (0 .. n^2 - 1) of every light: j mod n^2 with j its index among the lights of its level, in the
// buffer's order (each level's lights are contiguous in a build's instance buffer, so j = i - light_first; after a
// dynamic update the GPU's j is the light's slot instead, render/lgh/storage.h, and its exported lights are in a
// build's order).
std::vector<uint32_t> interleave_light_tiles(std::span<const shared::GridLight> lights, uint32_t n);

}  // namespace render::cpu
