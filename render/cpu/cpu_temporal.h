// CPU mirror of the `temporal` pass (render/passes/temporal.h): the same rules (shared/temporal.h) over the
// mirror's G-buffer and S, U, with its own history.
#pragma once
#include "render/cpu/cpu_lgh_shadow.h"
#include "render/cpu/cpu_renderer.h"
#include "shared/temporal.h"

namespace render::cpu {

// The filter's history: accumulated S and U, the surface seen (normal, view depth) and the state (r = instance + 1,
// g = history length, b = the unshadowed splat's luminance), all w x h; `valid` when the frame just before wrote them.
struct TemporalHistoryCpu {
    rt::Image s, u, surface, state;
    bool valid = false;
};

// Filters `su` (the shadow terms of the unshadowed `splat`) in place (S and U become the accumulated values) and replaces the history with this frame's.
// `view_proj` is this frame's camera (the history keeps each surface's view depth); `params` as the GPU pass
// gets them (thresholds, cap, lights_changed; history_valid, width and height are taken from `history`/`g`).
void cpu_temporal(const GBufferImages& g, const glm::mat4& view_proj, const rt::Image& splat, ShadowTrace& su, TemporalHistoryCpu& history,
                  shared::TemporalParams params);

}  // namespace render::cpu
