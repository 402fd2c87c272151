// Included by splat.frag and splat_count.frag (SPLAT_COUNT defined).
// One light's blended, unshadowed contribution at the pixel's G-buffer receiver, added to the indirect target.
// Counting (SPLAT_COUNT): nothing is discarded and a second target counts (blended, rasterised) fragments.
#include "include/scene.glsl"
#include "shared/lgh_splat.h"

layout(constant_id = 0) const bool k_raw_vpls = false;

layout(set = 0, binding = 2, scalar) readonly buffer LightBuf { GridLight lights[]; };
layout(set = 0, binding = 3, scalar) readonly buffer VplBuf { Vpl vpls[]; };
layout(set = 0, binding = 4, rgba32f) uniform readonly image2D g_position;
layout(set = 0, binding = 5, rgba32f) uniform readonly image2D g_normal;
layout(set = 0, binding = 6, rgba32f) uniform readonly image2D g_albedo;
layout(push_constant) uniform Push { float alpha; float eps2; uint min_level; uint pad0; } pc;

layout(location = 0) flat in uint v_light;
layout(location = 1) flat in uint v_top;
layout(location = 2) flat in float v_h1;
layout(location = 0) out vec4 o_indirect;
#ifdef SPLAT_COUNT
layout(location = 1) out vec2 o_count;   // (blended, rasterised) fragments
#endif

void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    vec4 pos = imageLoad(g_position, px);
    vec3 c = vec3(0.0);
    if (pos.w > 0.0) {
        SplatParams p;
        p.alpha = pc.alpha;
        p.h1 = v_h1;
        p.eps2 = pc.eps2;
        p.min_level = pc.min_level;
        p.top_level = v_top;
        vec3 n = imageLoad(g_normal, px).xyz;
        vec3 albedo = imageLoad(g_albedo, px).rgb;
        if (k_raw_vpls) {
            Vpl v = vpls[v_light];
            c = lgh_splat_radiance(p, 0u, v.position, v.normal, v.flux, pos.xyz, n, albedo);
        } else {
            GridLight g = lights[v_light];
            c = lgh_splat_radiance(p, g.level, g.centre, g.normal, g.intensity, pos.xyz, n, albedo);
        }
    }
    bool blended = c.x + c.y + c.z > 0.0;
#ifdef SPLAT_COUNT
    o_count = vec2(blended ? 1.0 : 0.0, 1.0);
#else
    if (!blended) discard;
#endif
    o_indirect = vec4(c, 0.0);
}
