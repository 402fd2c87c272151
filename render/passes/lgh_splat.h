// The LGH splat (`lgh-splat`, DESIGN.md §7): every grid light drawn as a camera-facing quad bounding its support
// sphere (the top level and lights around the eye as full-screen quads), each fragment adding the light's
// blended, unshadowed contribution at the pixel's G-buffer receiver into an additive RGBA32F target. The draw
// counts come from the LGH header on the GPU (pass lgh-splat-args: one indirect, non-instanced draw; a second one
// for the raw VPLs when lgh.min_level = 0), each light's screen quad from pass lgh-splat-quads, shrunk to the
// tiles whose receivers' bounding box (pass lgh-splat-tiles) comes within its support.
#pragma once
#include <string>

#include "render/lgh/build.h"
#include "render/passes/gbuffer.h"
#include "render/passes/pass_env.h"
#include "render/passes/vpl.h"
#include "runtime/image.h"
#include "shared/lgh_shadow.h"
#include "shared/lgh_splat.h"

namespace render::passes {

struct SplatOptions {
    float alpha = 1.0f;        // lgh.alpha
    uint32_t min_level = 1;    // lgh.min_level
    float eps = 0.0f;          // G-term bound ε (world units): lgh.epsilon x scene radius
    bool count = false;        // also count blended and rasterised fragments per pixel ("lgh.overdraw")
    // Shadow-sample selection (lgh.shadows): k sub-samples per pixel (0 = none), lights of level >= min level.
    uint32_t shadow_samples = 0;
    uint32_t shadow_min_level = 2;
    float shadow_jitter = 0.5f;
    uint32_t frame_seed = 0;
    bool reverse_order = false;   // draw the lights in reverse order (tests: the selection is order-independent)
    // Interleaved sampling (render/passes/interleave.h): n x n tiles; n > 1 makes the G-buffer given to the splat
    // and the shadow trace the de-interleaved one, and their outputs de-interleaved images.
    uint32_t interleave = 1;
    // Emission profile of the hierarchy's lights (shared/lgh_splat.h): cosine for VPLs, isotropic for the
    // many-light point lights (render/passes/many_lights.h).
    uint32_t profile = shared::k_lgh_profile_cosine;
    // Names of a second splat in the same frame: "" for the VPLs' ("lgh-splat", "indirect.unshadowed", ...);
    // "many" gives "many-lgh-splat", "many.indirect.unshadowed", ... (passes "<prefix>-", resources "<prefix>.").
    std::string prefix;
    // Draw the bounded lights in a second draw at their sphere's far depth with a "greater or equal" depth test
    // instead of at the near depth with "less or equal": receivers behind the support cost nothing (lights in free
    // space, supports that hold the eye). The same image (only B = 0 fragments are skipped), fewer rasterised
    // fragments (with `count`, the rasterised count is that of the two draws).
    bool far_cull = false;
    // Pass lgh-splat-tiles finds the bounding box of the receivers in each 4x4-pixel tile, and each bounded quad
    // shrinks to the tiles that can hold a receiver inside its support (shared/lgh_splat.h): the same image, fewer
    // rasterised fragments (setting lgh.tile_cull; off for comparisons).
    bool tile_cull = true;
};

// Pass and resource names of a splat, shadow trace or denoise with these options' prefix.
inline std::string prefixed_pass(const SplatOptions& o, const std::string& name) {
    return o.prefix.empty() ? name : o.prefix + "-" + name;
}
inline std::string prefixed_resource(const SplatOptions& o, const std::string& name) {
    return o.prefix.empty() ? name : o.prefix + "." + name;
}

// The interleave layout of the options for a screen of width x height (shaders/shared/lgh_splat.h).
shared::InterleaveLayout interleave_layout(const SplatOptions& o, uint32_t width, uint32_t height);

// The push constants of the splat and shadow-trace shaders.
struct SplatPush {
    float alpha, eps2;
    uint32_t min_level, width;
    uint32_t samples, shadow_min_level;
    float jitter;
    uint32_t frame_seed;
    uint32_t interleave, tile_w, tile_h, height;
};
// `width` x `height`: the screen (the graph's output size).
SplatPush splat_push(const SplatOptions& o, uint32_t width, uint32_t height);

// The shadow-sample parameters of shaders/shared/lgh_shadow.h (the GPU's push constants carry the same values).
inline shared::ShadowParams shadow_params(const SplatOptions& o) {
    return shared::ShadowParams{o.shadow_samples, o.shadow_min_level, o.shadow_jitter, o.frame_seed};
}

SplatOptions splat_options(const FrameSnapshot& snap);

struct SplatOutputs {
    ImageHandle indirect;   // "indirect.unshadowed" RGBA32F
    ImageHandle overdraw;   // "lgh.overdraw" RGBA32F: x blended, y rasterised fragments per pixel, when counting
    // With shadow samples: "shadow.slots" uint64 per pixel and sub-sample (race key bits << 32 | light id,
    // ~0 = no candidate) and "shadow.sums.<t>" RGBA32F, Σf of sub-samples 4t..4t+3.
    BufferHandle slots;
    std::vector<ImageHandle> sums;
};

rt::Result<SplatOutputs> add_lgh_splat(graph::FrameGraph& g, PassEnv& env, const GBuffer& gb,
                                       const lgh::LghHandles& lgh, const VplHandles& vpls,
                                       const SplatOptions& options);

// Overdraw statistics over the pixels with geometry (w > 0 in `position`) of an "lgh.overdraw" image.
struct OverdrawStats {
    double mean_blended = 0, p95_blended = 0, max_blended = 0;
    double mean_rasterised = 0, p95_rasterised = 0, max_rasterised = 0;
    uint64_t pixels = 0;
};
OverdrawStats overdraw_stats(const rt::Image& overdraw, const rt::Image& position);

}  // namespace render::passes
