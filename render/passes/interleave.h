// Interleaved sampling (issue L5, DESIGN.md §7): n x n pixel tiles, each lit by 1/n^2 of the grid lights (x n^2).
//   interleave-gbuffer  the G-buffer (position, normal, albedo, motion) and its depth de-interleaved into the n x n
//                       tiles of one n ceil(W/n) x n ceil(H/n) image (shaders/shared/lgh_splat.h has the layout);
//                       the splat (per-instance tile: the vertex shader moves each quad into its light's tile) and
//                       the shadow trace then run on it
//   interleave-merge    the de-interleaved splat, S and U back in screen order
//   interleave-filter   a geometry-aware separable Gaussian (9 taps, sigma 1.25) over them with the same weights: the
//                       walk from the centre stops at the first depth or normal discontinuity; on albedo-
//                       demodulated values (remodulated by the centre's albedo); before the ratio denoise
// With interleave = 1 none of these passes exists and the frame is exactly the non-interleaved one.
#pragma once
#include <vector>

#include "render/passes/gbuffer.h"
#include "render/passes/pass_env.h"
#include "shared/lgh_splat.h"

namespace render::passes {

struct InterleaveFilterOptions {
    float depth_threshold = 0.1f;    // interleave.depth_threshold: relative depth step |dz| / z of an edge
    float normal_threshold = 0.5f;   // interleave.normal_threshold: 1 - n_p.n_q of an edge
};
InterleaveFilterOptions interleave_filter_options(const FrameSnapshot& snap);

// The de-interleaved G-buffer: position, normal, albedo, motion ("interleave.gbuffer.*") and depth
// ("interleave.gbuffer.depth"); ids and emission are left invalid.
rt::Result<GBuffer> add_deinterleave(graph::FrameGraph& g, PassEnv& env, const GBuffer& gb,
                                     const shared::InterleaveLayout& layout);

// Up to three de-interleaved images back in screen order, named `names`, by a pass named `pass` (a frame may
// merge more than one set: the splat's overdraw count has its own).
rt::Result<std::vector<ImageHandle>> add_reinterleave(graph::FrameGraph& g, PassEnv& env,
                                                      const shared::InterleaveLayout& layout,
                                                      const std::vector<ImageHandle>& tiles,
                                                      const std::vector<std::string>& names,
                                                      const std::string& pass = "interleave-merge");

// The geometry-aware filter over up to three screen images (with the screen G-buffer), named `names`.
rt::Result<std::vector<ImageHandle>> add_interleave_filter(graph::FrameGraph& g, PassEnv& env, const GBuffer& gb,
                                                           const std::vector<ImageHandle>& images,
                                                           const std::vector<std::string>& names,
                                                           const InterleaveFilterOptions& options);

}  // namespace render::passes
