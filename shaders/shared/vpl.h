// Virtual point lights (DESIGN.md §6): a diffuse VPL at position y with normal n_y re-emits flux Φ (RGB, W,
// after the albedo of its surface) with radiant intensity Φ·cosθ_y/π toward x. Its contribution to the
// radiance leaving a diffuse point x is Φ·(ρ_x/π)·cosθ_x·cosθ_y/(π·(d² + ε²)), with the G-term bound
// d² -> d² + ε² shared by the LGH, the brute-force VPL sum and the mirror.
#ifndef GRID_SHARED_VPL_H
#define GRID_SHARED_VPL_H
#include "lang.h"

GRID_SHARED_BEGIN

struct Vpl {
    vec3 position;
    uint slot;      // path * max_bounces + bounce within its emitter, plus the emitter's first slot: a stable id
    vec3 normal;    // unit
    uint emitter;   // index of the emitter in the frame snapshot
    vec3 flux;      // W, RGB
    uint pad0;
};

// One emitter's share of the frame's light paths (the GPU table the VPL-generation pass reads).
struct GpuEmitter {
    uint light;        // index into the frame's lights
    uint first_path;   // this emitter's paths are [first_path, first_path + path_count) of the frame
    uint path_count;   // paths launched (the flux of every VPL divides by it)
    uint max_bounces;  // VPLs per path at most
    uint first_slot;   // its slots start here: slot = first_slot + path * max_bounces + bounce
    uint seed;
    uint pad0, pad1;
};

// The unit direction w from x toward an emitter at y, and d² = |y − x|² (0 when y = x: the emitter adds nothing).
GRID_FN vec4 emitter_direction(vec3 y, vec3 x) {
    vec3 to_emitter = y - x;
    float d2 = dot(to_emitter, to_emitter);
    float d = sqrt(d2);
    if (d <= 0.0f) return vec4(0.0f);
    vec3 w = to_emitter / d;
    return vec4(w.x, w.y, w.z, d2);
}

// Φ·(ρ_x/π)·cosθ_x·cosθ_y/(π·(d² + ε²)): the radiance leaving a diffuse x lit by a diffuse emitter of flux Φ.
GRID_FN vec3 emitter_radiance(vec3 phi, vec3 albedo, float cos_x, float cos_y, float d2, float eps2) {
    return phi * albedo * (k_inv_pi * k_inv_pi * cos_x * cos_y / (d2 + eps2));
}

// The unshadowed radiance at x (unit normal n, albedo) from a diffuse emitter at y with normal n_y and flux
// phi, with the G-term bound eps2 = ε² (grid lights emit with lgh_light_radiance, shared/lgh_splat.h).
GRID_FN vec3 vpl_radiance(vec3 y, vec3 n_y, vec3 phi, vec3 x, vec3 n, vec3 albedo, float eps2) {
    vec4 e = emitter_direction(y, x);
    if (e.w <= 0.0f) return vec3(0.0f);
    vec3 w = vec3(e.x, e.y, e.z);
    return emitter_radiance(phi, albedo, max(dot(n, w), 0.0f), max(-dot(n_y, w), 0.0f), e.w, eps2);
}

// The fraction of the unbounded G-term that the bound removes: 1 − (G with d² + ε²)/(G with d²) = ε²/(d² + ε²),
// the same for every cosine. Bias compensation (render/cpu/bias_compensation.h) gathers the light this drops.
GRID_FN float g_bound_removed_fraction(float d2, float eps2) {
    float s = d2 + eps2;
    return s > 0.0f ? eps2 / s : 0.0f;
}

// Isotropic emitters (point lights entering an LGH as many-light members, issue 18). A point light of radiant
// intensity I (W/sr) emits flux Φ = 4π I in every direction alike: its radiant intensity toward x is Φ/(4π) with
// no cosθ_y factor, and its contribution to the radiance leaving x is Φ·(ρ_x/π)·cosθ_x/(4π·(d² + ε²)). With
// ε = 0 this is exactly the direct pass's unshadowed I·(ρ/π)·cosθ_x/d² (shared/lights.h, range 0). Φ is what the
// hierarchy aggregates (trilinear weights conserve it), so grid lights of point lights keep the same units.
GRID_CONST float k_isotropic_flux_per_intensity = 12.5663706143592f;   // 4π sr

GRID_FN vec3 isotropic_flux(vec3 intensity) { return intensity * k_isotropic_flux_per_intensity; }

GRID_FN vec3 isotropic_radiance(vec3 y, vec3 phi, vec3 x, vec3 n, vec3 albedo, float eps2) {
    vec3 to_light = y - x;
    float d2 = dot(to_light, to_light);
    float d = sqrt(d2);
    if (d <= 0.0f) return vec3(0.0f);
    float cos_x = max(dot(n, to_light / d), 0.0f);
    return phi * albedo * (0.25f * k_inv_pi * k_inv_pi * cos_x / (d2 + eps2));
}

GRID_FN vec3 vpl_contribution(Vpl v, vec3 x, vec3 n, vec3 albedo, float eps2) {
    return vpl_radiance(v.position, v.normal, v.flux, x, n, albedo, eps2);
}

GRID_SHARED_END
#endif
