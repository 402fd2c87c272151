// The G-buffer: a visibility pass rasterises (instance, triangle) ids with depth, then a compute resolve
// intersects each pixel's camera ray with that triangle (shared/surface.h) and writes the surface attributes.
#pragma once
#include "render/passes/pass_env.h"

namespace render::passes {

struct GBuffer {
    ImageHandle ids;       // "gbuffer.ids"       RG32UI: instance + 1 (0 = background), triangle
    ImageHandle depth;     // "gbuffer.depth"     D32
    ImageHandle position;  // "gbuffer.position"  RGBA32F: world xyz, w = 1 on geometry
    ImageHandle normal;    // "gbuffer.normal"    RGBA32F: shading normal facing the camera
    ImageHandle albedo;    // "gbuffer.albedo"    RGBA32F
    ImageHandle emission;  // "gbuffer.emission"  RGBA32F: emitted radiance
    ImageHandle motion;    // "gbuffer.motion"    RGBA32F: xy = previous pixel - pixel, z = distance to camera,
                           //                     w = view depth last frame (shared::view_depth)
};

rt::Result<GBuffer> add_gbuffer(graph::FrameGraph& g, PassEnv& env);

}  // namespace render::passes
