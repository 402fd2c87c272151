// Last frame's history at this pixel's surface, shared by the temporal passes (temporal.comp, temporal_indirect.comp):
// the bilinear taps around the previous position q that saw the same surface (shared/temporal.h has the rule).
// The including shader declares the images prev_surface (normal, view depth) and prev_state (instance + 1, length,
// splat bits) and the push constant pc.tp (TemporalParams).
#ifndef GRID_TEMPORAL_REPROJECT_GLSL
#define GRID_TEMPORAL_REPROJECT_GLSL

bool inside(ivec2 t) { return t.x >= 0 && t.y >= 0 && t.x < int(pc.tp.width) && t.y < int(pc.tp.height); }

bool tap_ok(ivec2 t, uint instance, vec3 n, float z) {
    if (!inside(t)) return false;
    vec4 ps = imageLoad(prev_surface, t);
    return temporal_tap_ok(pc.tp, instance, n, z, imageLoad(prev_state, t).x, ps.xyz, ps.w);
}

// The taps of the surface (instance, normal n, expected previous view depth z) seen at q (last frame's continuous
// pixel coordinates): false without history (no valid history, or the nearest previous pixel saw another surface,
// or no tap passes); else `base` (the top-left tap), the weights `w` of the four taps (0 for those that fail, sum
// `wsum`) and the nearest previous pixel.
bool reproject(vec2 q, uint instance, vec3 n, float z, out ivec2 base, out vec4 w, out float wsum, out ivec2 nearest) {
    base = ivec2(0);
    w = vec4(0.0);
    wsum = 0.0;
    nearest = ivec2(floor(q));
    if (pc.tp.history_valid == 0u || !tap_ok(nearest, instance, n, z)) return false;
    vec2 o = q - vec2(0.5);
    base = ivec2(floor(o));
    vec2 f = o - vec2(base);
    for (uint i = 0u; i < 4u; ++i) {
        if (!tap_ok(base + ivec2(int(i & 1u), int(i >> 1u)), instance, n, z)) continue;
        w[i] = temporal_bilinear(f, i);
        wsum += w[i];
    }
    return wsum > 1e-4;
}

// result = a previous image's value at the taps, normalised (taps that failed, weight 0, are not read: they may lie
// outside the image).
#define TEMPORAL_GATHER(result, image, base, w, wsum)                                                          \
    {                                                                                                          \
        result = vec3(0.0);                                                                                    \
        for (uint i_ = 0u; i_ < 4u; ++i_)                                                                      \
            if (w[i_] > 0.0) result += w[i_] * imageLoad(image, base + ivec2(int(i_ & 1u), int(i_ >> 1u))).rgb; \
        result /= wsum;                                                                                        \
    }

#endif
