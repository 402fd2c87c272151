// Shadowed LGH light (DESIGN.md §7), after the splat chose k shadow samples per pixel (render/passes/lgh_splat.h):
//   shadow-trace    per sub-sample, the winner's jittered position again, U = F Σf / f and S = U V with an any-hit
//                   ray; the averages over the k sub-samples ("shadow.s", "shadow.u")
//   shadow-denoise  à-trous steps over S and U with the same edge-stopping weights, then the shadowed indirect
//                   light = splat x lum(F(S)) / lum(F(U)) ("indirect")
// With interleaved sampling (options.interleave > 1) the trace runs on the de-interleaved G-buffer and writes
// "interleave.tiles.s" / "interleave.tiles.u" in de-interleaved space; the denoise takes the re-interleaved,
// filtered S and U (render/passes/interleave.h).
#pragma once
#include "render/lgh/build.h"
#include "render/passes/gbuffer.h"
#include "render/passes/lgh_splat.h"
#include "render/passes/pass_env.h"

namespace render::passes {

inline constexpr uint32_t k_shadow_denoise_steps = 3;   // taps 1, 2 and 4 pixels apart

struct ShadowImages {
    ImageHandle s, u;   // RGBA32F
};

rt::Result<ShadowImages> add_shadow_trace(graph::FrameGraph& g, PassEnv& env, const GBuffer& gb,
                                          const lgh::LghHandles& lgh, const SplatOutputs& splat,
                                          const SplatOptions& options, BufferHandle& counters);

// The shadowed indirect light; `steps` à-trous steps (0: the ratio of the raw S and U).
// `prefix` names a second denoise in the frame (SplatOptions::prefix: "many" -> "many-shadow-denoise").
rt::Result<ImageHandle> add_shadow_denoise(graph::FrameGraph& g, PassEnv& env, const GBuffer& gb, ImageHandle splat,
                                           const ShadowImages& su, uint32_t steps = k_shadow_denoise_steps,
                                           const std::string& prefix = "");

}  // namespace render::passes
