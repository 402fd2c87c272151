// Bias compensation for the G-term bound (Kollig & Keller 2004, the "Bias Compensation" slide of seed 000),
// on the CPU path. The VPL sum bounds the geometry term, d² -> d² + ε², and so drops the fraction
// ε²/(d² + ε²) of every VPL's light (shared::g_bound_removed_fraction); the energy lost sits where receivers and
// VPLs are close: concave corners and contacts. This gathers it back by path tracing from each pixel:
//   R(x) = ∫ (ρ_x/π) L(y(ω)→x) cosθ_x ε²/(d(ω)² + ε²) dω,
// where L(y→x) is the light the VPL set stands for at y — the direct light of the emitters' lights, the bounded
// VPL sum of the VPLs one bounce lower, and R(y) again — each term limited to the bounces the emitter's VPLs
// carry. The bounded VPL sum plus R then has the expectation of the unbounded VPL sum (a test checks it against
// the path tracer limited to the same bounces). Estimated with cosine-sampled directions, Russian roulette on
// the removed fraction (gather rays far from any surface rarely continue) and the VPL sum at a gathered point
// estimated from VPLs sampled in proportion to their flux, each with a shadow ray: unbiased, noisy, and costly
// only near surfaces. Added to the bounded sum it replaces (gi=ir) or to the LGH that approximates that sum.
#pragma once
#include <cstdint>
#include <vector>

#include "render/snapshot/frame_snapshot.h"
#include "runtime/error.h"
#include "runtime/image.h"
#include "shared/vpl.h"

namespace render::cpu {

class RayScene;
struct GBufferImages;

struct CompensationOptions {
    uint32_t spp = 16;               // gather directions per pixel
    uint32_t vpl_samples = 32;       // VPLs sampled for the VPL sum at a gathered point
    float roulette_fraction = 0.1f;  // a gather step goes on with probability min(1, removed fraction / this)
    uint32_t seed = 0;
};

// From the settings ir.compensation_spp and seed.
CompensationOptions compensation_options(const FrameSnapshot& snap);

struct Compensation {
    rt::Image radiance;   // "compensation": add to the bounded VPL sum
    // "compensation.removed": per pixel, the mean removed fraction ε²/(d² + ε²) over cosine-weighted directions
    // — the share of the hemisphere's G-term the bound takes away there (in every channel).
    rt::Image removed;
    uint64_t gathers = 0;   // points at which the VPL sum was estimated
    uint64_t rays = 0;      // gather and shadow rays traced
};

// Errors: the snapshot's VPL plan cannot be made (see plan_vpl_paths). `vpls` are the frame's VPLs (their
// `emitter` and `slot` give each one's emitter and bounce).
rt::Result<Compensation> cpu_bias_compensation(const FrameSnapshot& snap, const GBufferImages& g,
                                               const std::vector<shared::Vpl>& vpls, const RayScene& rays,
                                               const CompensationOptions& options);

}  // namespace render::cpu
