// Temporal filtering of the shadow ratio's terms (issue L6, DESIGN.md §7), shared by the `temporal` pass
// (shaders/temporal/temporal.comp) and its CPU mirror (render/cpu/cpu_temporal.cpp).
//
// Per pixel p with a surface: the G-buffer's motion gives where the surface was last frame (q = p + ½ + m.xy,
// continuous pixel coordinates) and how far it was along the previous view axis (m.w). The history is kept only
// when the previous pixel nearest q saw the same instance, at the expected depth, with a similar normal; the four
// bilinear taps around q that pass the same test are blended. On a frame whose LGH was rebuilt (lights changed),
// a pixel whose unshadowed splat moved by more than light_threshold (relative) starts again. The kept history is
// clamped to the current 3x3 neighbourhood's mean ± γσ and blended with the current value with weight 1/n, n the
// history length (capped at max_history): an exact running mean up to the cap, an exponential one after it.
// History fix: while n <= fix_frames (a pixel just disoccluded, reset or starting), what enters the mean is not the
// pixel's own S and U but their average over the 3x3 neighbours of the same surface (same instance, depth, normal),
// so a pixel that lost its history does not stand out as noise for the next frames.
// The final indirect (temporal.indirect, optional): after the ratio denoise, the shadowed indirect light is
// accumulated through the same taps, clamped to its own 3x3 neighbourhood, with no history fix (the denoise already
// averaged it spatially). While the pixel's S and U history is still shorter than its cap (starting, reset,
// disoccluded) the denoised value already holds everything the frames since the restart know, so the final indirect
// restarts with it (averaging the earlier, noisier frames in would only add their noise); once S and U run at the
// cap (an exponential window) the final indirect accumulates on top with its own length, capped at max_history.
#ifndef GRID_SHARED_TEMPORAL_H
#define GRID_SHARED_TEMPORAL_H
#include "color.h"
#include "lang.h"

GRID_SHARED_BEGIN

struct TemporalParams {
    float depth_threshold;   // temporal.depth_threshold: |z_prev - z_expected| / z_expected that rejects a tap
    float normal_threshold;  // temporal.normal_threshold: dot(n_prev, n) below it rejects a tap
    float clamp_gamma;       // temporal.clamp: history clamped to mean ± γσ of the 3x3 neighbourhood (0: no clamp)
    float light_threshold;   // temporal.light_threshold: relative change of the splat's luminance that resets a pixel
    uint max_history;        // temporal.max_history
    uint fix_frames;         // temporal.fix_frames: history lengths that take the same-surface 3x3 mean (0: off)
    uint lights_changed;     // 1 on a frame whose LGH was rebuilt
    uint history_valid;      // 0 when no previous frame wrote the history (first frame, resize, temporal was off)
    uint width;
    uint height;
};

// Whether a previous pixel (instance + 1, normal, view depth) can give history to the current surface.
GRID_FN bool temporal_tap_ok(TemporalParams tp, uint instance, vec3 normal, float expected_depth, uint prev_instance,
                             vec3 prev_normal, float prev_depth) {
    if (instance == 0u || prev_instance != instance) return false;
    if (abs(prev_depth - expected_depth) > tp.depth_threshold * max(expected_depth, 1e-6f)) return false;
    return dot(prev_normal, normal) >= tp.normal_threshold;
}

// Whether a pixel of history length n takes the neighbourhood's same-surface mean instead of its own value.
GRID_FN bool temporal_fix(TemporalParams tp, uint length) { return length <= tp.fix_frames; }

// Bilinear weight of tap i (x offset i & 1, y offset i >> 1) for the fractional position f.
GRID_FN float temporal_bilinear(vec2 f, uint i) {
    float wx = (i & 1u) != 0u ? f.x : 1.0f - f.x;
    float wy = (i >> 1u) != 0u ? f.y : 1.0f - f.y;
    return wx * wy;
}

// A frame with rebuilt lights: does the luminance of the pixel's unshadowed splat (exact, not sampled) differ from
// the one its history saw by more than the threshold?
GRID_FN bool temporal_light_reset(TemporalParams tp, float history_splat, float current_splat) {
    if (tp.lights_changed == 0u) return false;
    return abs(history_splat - current_splat) > tp.light_threshold * max(max(history_splat, current_splat), 1e-30f);
}

// The history clamped to the neighbourhood's mean ± γσ (γ = 0 leaves it).
GRID_FN vec3 temporal_clamp(TemporalParams tp, vec3 history, vec3 mean, vec3 mean_sq) {
    if (tp.clamp_gamma <= 0.0f) return history;
    vec3 sigma = sqrt(max(mean_sq - mean * mean, vec3(0.0f)));
    return clamp(history, mean - tp.clamp_gamma * sigma, mean + tp.clamp_gamma * sigma);
}

// The history length after this frame: 1 without history, else one more, capped.
GRID_FN uint temporal_length(TemporalParams tp, bool kept, uint previous_length) {
    return kept ? min(previous_length + 1u, max(tp.max_history, 1u)) : 1u;
}

// The running mean's update: the current value with weight 1/n.
GRID_FN vec3 temporal_blend(vec3 history, vec3 current, uint length) {
    return mix(history, current, 1.0f / float(max(length, 1u)));
}

// The final indirect's history length from the length the S and U filter gave the pixel this frame and the final
// indirect's own length last frame: 1 (restart) without valid history (history_valid = 0: first frame, option just
// switched on) or while S and U are below their cap (max_history 1: never accumulates).
GRID_FN uint temporal_indirect_length(TemporalParams tp, uint state_length, uint previous_length) {
    if (tp.history_valid == 0u || state_length < max(tp.max_history, 2u)) return 1u;
    return min(previous_length + 1u, tp.max_history);
}

GRID_SHARED_END
#endif
