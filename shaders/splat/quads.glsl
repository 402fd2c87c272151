// Included by quads.comp and quads_tiles.comp (SPLAT_TILE_CULL: cull and shrink the quads against
// lgh-splat-tiles' receiver boxes, shared/lgh_splat.h).
#include "include/scene.glsl"
#include "shared/dispatch.glsl"
#include "shared/lgh_splat.h"

layout(local_size_x = 64) in;
layout(constant_id = 0) const bool k_raw_vpls = false;   // the lights are the raw VPLs (level 0)

SCENE_FRAME(0)
layout(set = 0, binding = 1, scalar) readonly buffer HeaderBuf { LghHeader hdr; };
layout(set = 0, binding = 2, scalar) readonly buffer LightBuf { GridLight lights[]; };
layout(set = 0, binding = 3, scalar) readonly buffer VplBuf { Vpl vpls[]; };
layout(set = 0, binding = 4, std430) readonly buffer CountBuf { uint vpl_count; uint overflow; } count;
layout(set = 0, binding = 5, scalar) writeonly buffer QuadBuf { SplatQuad quads[]; };
#ifdef SPLAT_TILE_CULL
layout(set = 0, binding = 6, std430) readonly buffer TileBuf { SplatTile tiles[]; };
#endif
layout(push_constant) uniform Push {
    float alpha; uint min_level; uint capacity;   // capacity: quads the buffer holds
    uint interleave; uint width; uint height; uint tile_w; uint tile_h;
} pc;

#ifdef SPLAT_TILE_CULL
// The rectangle shrunk to the tiles whose receivers' box comes within the support of the centre (empty when
// none does); kept as it is when it covers more than k_splat_tile_max tiles.
vec4 cull_to_tiles(vec4 rect, vec3 centre, float support) {
    InterleaveLayout il = InterleaveLayout(pc.interleave, pc.width, pc.height, pc.tile_w, pc.tile_h);
    uvec2 image = uvec2(interleave_image_width(il), interleave_image_height(il));   // the splat's image
    vec2 fb = vec2(image);
    ivec2 grid = ivec2(splat_tile_grid(image));
    ivec2 lo = clamp(ivec2(floor((rect.xy * 0.5 + 0.5) * fb)) / int(k_splat_tile), ivec2(0), grid - 1);
    ivec2 hi = clamp(ivec2(ceil((rect.zw * 0.5 + 0.5) * fb)) / int(k_splat_tile), ivec2(0), grid - 1);
    ivec2 n = hi - lo + 1;
    if (uint(n.x * n.y) > k_splat_tile_max) return rect;
    ivec2 keep_lo = grid, keep_hi = ivec2(-1);
    for (int ty = lo.y; ty <= hi.y; ++ty)
        for (int tx = lo.x; tx <= hi.x; ++tx)
            if (splat_tile_reaches(tiles[ty * grid.x + tx], centre, support)) {
                keep_lo = min(keep_lo, ivec2(tx, ty));
                keep_hi = max(keep_hi, ivec2(tx, ty));
            }
    if (keep_hi.x < 0) return vec4(1.0, 1.0, -1.0, -1.0);
    vec2 t0 = vec2(keep_lo * int(k_splat_tile)) / fb * 2.0 - 1.0;
    vec2 t1 = vec2((keep_hi + 1) * int(k_splat_tile)) / fb * 2.0 - 1.0;
    return vec4(max(rect.xy, t0), min(rect.zw, t1));
}
#endif

void main() {
    uint i = linear_invocation_index();
    uint n = k_raw_vpls ? min(count.vpl_count, pc.capacity) : min(hdr.lights, pc.capacity);
    if (i >= n) return;
    SplatParams p;
    p.alpha = pc.alpha;
    p.h1 = hdr.level[0].spacing;
    p.eps2 = 0.0;                       // the support does not depend on the G-term bound
    p.min_level = pc.min_level;
    p.top_level = hdr.levels;
    p.profile = k_lgh_profile_cosine;   // the support does not depend on the profile
    vec3 centre;
    uint level;
    if (k_raw_vpls) {
        centre = vpls[i].position;
        level = 0u;
    } else {
        GridLight g = lights[i];
        if (!lgh_light_emits(g)) {   // an empty slot of an updated hierarchy: not drawn
            SplatQuad e;
            e.rect = vec4(1.0, 1.0, -1.0, -1.0);
            e.near_z = e.far_z = 0.0;
            e.bounded = 1u;
            e.pad = 0u;
            quads[i] = e;
            return;
        }
        centre = g.centre;
        level = g.level;
    }
    vec2 pad = 2.0 / vec2(frame.width, frame.height);
    float support = lgh_splat_support(p, level);
    vec4 rect = splat_rect(frame.camera.view_proj, centre, support, pad);
    // Bounded quads stand at the sphere's near depth: the depth test (<= the G-buffer's) drops receivers in front
    // of it. Full-screen quads stand at depth 0 and pass everywhere.
    bool full = rect == vec4(-1.0, -1.0, 1.0, 1.0);
    SplatQuad q;
    q.near_z = full ? 0.0 : max(splat_near_depth(frame.camera.view_proj, centre, support), 0.0);
    q.bounded = support >= 0.0 ? 1u : 0u;
    q.far_z = q.bounded != 0u ? splat_far_depth(frame.camera.view_proj, centre, support) : q.near_z;
    q.pad = 0u;
    // Interleaved sampling: light j of its level lights only tile j mod n^2 (after an update light_first is 0: j is
    // the light's slot, which it keeps from update to update); its screen rectangle moves into that
    // tile (screen pixel centre x + 0.5 -> tile pixel centre (x - tx) / n + 0.5 of tile column tx), clamped to the
    // tile so that it never reaches a neighbour.
    if (pc.interleave > 1u && rect.x <= rect.z) {
        uint j = k_raw_vpls ? i : i - hdr.level[level - 1u].light_first;
        uint t = interleave_light_tile(pc.interleave, j);
        vec2 tile = vec2(float(t % pc.interleave), float(t / pc.interleave));
        vec2 screen = vec2(pc.width, pc.height);
        vec2 tsize = vec2(pc.tile_w, pc.tile_h);
        vec2 fb = tsize * float(pc.interleave);
        vec2 lo = (rect.xy * 0.5 + 0.5) * screen;
        vec2 hi = (rect.zw * 0.5 + 0.5) * screen;
        vec2 origin = tile * tsize;
        lo = clamp(origin + (lo - tile - 0.5) / float(pc.interleave) + 0.5, origin, origin + tsize);
        hi = clamp(origin + (hi - tile - 0.5) / float(pc.interleave) + 0.5, origin, origin + tsize);
        rect = vec4(lo / fb * 2.0 - 1.0, hi / fb * 2.0 - 1.0);
    }
    // Tile culling: the quad keeps only the tiles that can hold a receiver inside the support (not for full-screen
    // quads: the eye inside the sphere, or the top level).
#ifdef SPLAT_TILE_CULL
    if (q.bounded != 0u && !full && rect.x <= rect.z) rect = cull_to_tiles(rect, centre, support);
#endif
    q.rect = rect;
    quads[i] = q;
}
