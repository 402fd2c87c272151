// Included by the splat fragment shaders (splat*.frag), which define:
//   SPLAT_COUNT      a second target counts (blended, rasterised) fragments; nothing is discarded
//   SPLAT_SELECT N   shadow-sample selection: N targets (after the counter, if any) sum each sub-sample's
//                    candidate weights, 4 sub-samples per target, and a 64-bit slot per sub-sample keeps the
//                    race's winner (lgh_shadow.h)
// One light's blended, unshadowed contribution at the pixel's G-buffer receiver, added to the indirect target.
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_shader_atomic_int64 : require
#include "include/scene.glsl"
#include "shared/lgh_shadow.h"
#include "shared/lgh_splat.h"

// The depth test runs before the shader. Without this the selection's slot atomics (side effects) would make it run
// after: every fragment of a light's quad would be shaded, the receivers the depth test drops included (they lie
// outside the support: B = 0, no candidate, no atomic, so the image is the same either way). On lavapipe this was
// most of the shadowed splat's time (arena, 100K many-light members, 128^2, k 4: 1818 ms late, 631 ms early).
layout(early_fragment_tests) in;

layout(constant_id = 0) const bool k_raw_vpls = false;
layout(constant_id = 2) const uint k_profile = 0u;   // k_lgh_profile_cosine (VPLs) or _isotropic (point lights)

layout(set = 0, binding = 2, scalar) readonly buffer LightBuf { GridLight lights[]; };
layout(set = 0, binding = 3, scalar) readonly buffer VplBuf { Vpl vpls[]; };
layout(set = 0, binding = 4, rgba32f) uniform readonly image2D g_position;
layout(set = 0, binding = 5, rgba32f) uniform readonly image2D g_normal;
layout(set = 0, binding = 6, rgba32f) uniform readonly image2D g_albedo;
#ifdef SPLAT_SELECT
layout(set = 0, binding = 7, std430) buffer SlotBuf { uint64_t slots[]; };
#endif
layout(push_constant) uniform Push {
    float alpha; float eps2; uint min_level; uint width;
    uint samples; uint shadow_min_level; float jitter; uint frame_seed;
    uint interleave; uint tile_w; uint tile_h; uint height;
} pc;

layout(location = 0) flat in uint v_light;
layout(location = 1) flat in uint v_top;
layout(location = 2) flat in float v_h1;
layout(location = 0) out vec4 o_indirect;
#ifdef SPLAT_COUNT
layout(location = 1) out vec2 o_count;   // (blended, rasterised) fragments
#define SUM_LOCATION 2
#else
#define SUM_LOCATION 1
#endif
#ifdef SPLAT_SELECT
layout(location = SUM_LOCATION) out vec4 o_sums[SPLAT_SELECT];
#endif

void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    vec4 pos = imageLoad(g_position, px);
    vec3 c = vec3(0.0);
#ifdef SPLAT_SELECT
    float f[4 * SPLAT_SELECT];
    for (int i = 0; i < 4 * SPLAT_SELECT; ++i) f[i] = 0.0;
#endif
    bool selected = false;
    if (pos.w > 0.0) {
        SplatParams p;
        p.alpha = pc.alpha;
        p.h1 = v_h1;
        p.eps2 = pc.eps2;
        p.min_level = pc.min_level;
        p.top_level = v_top;
        p.profile = k_profile;
        vec3 n = imageLoad(g_normal, px).xyz;
        vec3 albedo = imageLoad(g_albedo, px).rgb;
        // Interleaved sampling: the light's contribution x n^2 (its tile holds 1 / n^2 of the lights).
        float scale = interleave_scale(pc.interleave);
        if (k_raw_vpls) {
            Vpl v = vpls[v_light];
            c = lgh_splat_radiance(p, 0u, v.position, v.normal, abs(v.normal), v.flux * scale, pos.xyz, n, albedo);
        } else {
            GridLight g = lights[v_light];
            vec3 intensity = g.intensity * scale;
            c = lgh_splat_radiance(p, g.level, g.centre, g.normal, g.normal_abs, intensity, pos.xyz, n, albedo);
#ifdef SPLAT_SELECT
            if (c.x + c.y + c.z > 0.0) {
                ShadowParams sh = ShadowParams(pc.samples, pc.shadow_min_level, pc.jitter, pc.frame_seed);
                InterleaveLayout il = InterleaveLayout(pc.interleave, pc.width, pc.height, pc.tile_w, pc.tile_h);
                uint pixel = interleave_hash_pixel(il, uvec2(px));      // the screen pixel's index
                uint slot_pixel = uint(px.y) * pc.tile_w * pc.interleave + uint(px.x);
                for (uint m = 0u; m < pc.samples; ++m) {
                    ShadowCandidate cand = shadow_candidate(p, sh, pixel, m, v_light, g, intensity, pos.xyz, n, albedo);
                    if (!(cand.weight > 0.0)) continue;
                    f[m] = cand.weight;
                    selected = true;
                    uint64_t key = (uint64_t(shadow_key_bits(cand)) << 32) | uint64_t(v_light);
                    uint slot = slot_pixel * pc.samples + m;
                    // Slots only decrease: read first, and race only when this key would win.
                    if (key < slots[slot]) atomicMin(slots[slot], key);
                }
            }
#endif
        }
    }
    bool blended = c.x + c.y + c.z > 0.0;
#ifdef SPLAT_COUNT
    o_count = vec2(blended ? 1.0 : 0.0, 1.0);
#else
    if (!blended && !selected) discard;
#endif
    o_indirect = vec4(c, 0.0);
#ifdef SPLAT_SELECT
    for (int t = 0; t < SPLAT_SELECT; ++t) o_sums[t] = vec4(f[4 * t], f[4 * t + 1], f[4 * t + 2], f[4 * t + 3]);
#endif
}
