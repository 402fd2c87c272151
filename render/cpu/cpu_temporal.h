// CPU mirror of the `temporal` and `temporal-indirect` passes (render/passes/temporal.h): the same rules
// (shared/temporal.h) over the mirror's G-buffer, S, U and final indirect, with its own history.
#pragma once
#include "render/cpu/cpu_lgh_shadow.h"
#include "render/cpu/cpu_renderer.h"
#include "shared/temporal.h"

namespace render::cpu {

// The filter's history: accumulated S and U, the surface seen (normal, view depth) and the state (r = instance + 1,
// g = history length, b = the unshadowed splat's luminance), all w x h; `valid` when the frame just before wrote
// them. `indirect`: the accumulated final indirect (temporal.indirect), `indirect_valid` likewise.
struct TemporalHistoryCpu {
    rt::Image s, u, surface, state;
    bool valid = false;
    rt::Image indirect;
    bool indirect_valid = false;
};

// Filters `su` (the shadow terms of the unshadowed `splat`) in place (S and U become the accumulated values) and
// returns this frame's history (S, U, surface, state; the indirect not yet written) from last frame's `previous`.
// `view_proj` is this frame's camera (the history keeps each surface's view depth); `params` as the GPU pass gets
// them (thresholds, cap, lights_changed; history_valid, width and height are taken from `previous`/`g`).
TemporalHistoryCpu cpu_temporal(const GBufferImages& g, const glm::mat4& view_proj, const rt::Image& splat,
                                ShadowTrace& su, const TemporalHistoryCpu& previous, shared::TemporalParams params);

// temporal.indirect: accumulates the denoised `indirect` in place with `current`'s history lengths (the frame's
// cpu_temporal() result) and last frame's `previous` history; writes current.indirect.
void cpu_temporal_indirect(const GBufferImages& g, rt::Image& indirect, const TemporalHistoryCpu& previous,
                           TemporalHistoryCpu& current, shared::TemporalParams params);

}  // namespace render::cpu
