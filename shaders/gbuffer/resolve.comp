#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
// G-buffer resolve: the camera ray through each pixel centre intersected with the triangle the visibility
// buffer holds there (shared/surface.h — the CPU mirror resolves its Embree hits with the same function).
#include "include/scene.glsl"
#include "shared/camera.h"
#include "shared/surface.h"

layout(local_size_x = 8, local_size_y = 8) in;
SCENE_FRAME(0)
SCENE_POSITIONS(1)
SCENE_NORMALS(2)
SCENE_UVS(3)
SCENE_TRIANGLES(4)
SCENE_MESHES(5)
SCENE_INSTANCES(6)
SCENE_MATERIALS(7)
SCENE_TEXTURES(8)
SCENE_TEXELS(9)
layout(set = 0, binding = 10, rg32ui) uniform readonly uimage2D visibility;
layout(set = 0, binding = 11, rgba32f) uniform writeonly image2D out_position;   // xyz, w = 1 on geometry
layout(set = 0, binding = 12, rgba32f) uniform writeonly image2D out_normal;     // shading normal, w = 0
layout(set = 0, binding = 13, rgba32f) uniform writeonly image2D out_albedo;     // rgb, a = 1
layout(set = 0, binding = 14, rgba32f) uniform writeonly image2D out_emission;   // rgb radiance
layout(set = 0, binding = 15, rgba32f) uniform writeonly image2D out_motion;     // previous pixel - pixel (xy), z: distance to the eye, w: last frame's view depth

#include "include/material.glsl"

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= int(frame.width) || p.y >= int(frame.height)) return;
    uvec2 id = imageLoad(visibility, p).xy;
    if (id.x == 0u) {
        imageStore(out_position, p, vec4(0.0));
        imageStore(out_normal, p, vec4(0.0));
        imageStore(out_albedo, p, vec4(0.0));
        imageStore(out_emission, p, vec4(0.0));
        imageStore(out_motion, p, vec4(0.0));
        return;
    }
    uint inst_index = id.x - 1u;
    GpuInstance inst = instances[inst_index];
    GpuMesh mesh = meshes[inst.mesh];
    uvec3 t = triangles[mesh.first_triangle + id.y];
    uint b = mesh.first_vertex;
    vec3 o = frame.camera.position;
    vec3 d = camera_ray_direction(frame.camera, vec2(p) + vec2(0.5));
    Surface s = resolve_surface(o, d, positions[b + t.x], positions[b + t.y], positions[b + t.z],
                                normals[b + t.x], normals[b + t.y], normals[b + t.z],
                                uvs[b + t.x], uvs[b + t.y], uvs[b + t.z],
                                inst.world, inst.prev_world, inst.normal_matrix, inst_index, id.y);
    GpuMaterial m = materials[inst.material];
    vec2 prev = reproject(frame.camera, s.prev_position);
    imageStore(out_position, p, vec4(s.position, 1.0));
    imageStore(out_normal, p, vec4(s.normal, 0.0));
    imageStore(out_albedo, p, vec4(material_albedo(m, s.uv), 1.0));
    imageStore(out_emission, p, vec4(m.emission, 0.0));
    imageStore(out_motion, p, vec4(prev - (vec2(p) + vec2(0.5)), s.t * length(d),
                                  view_depth(frame.camera.prev_view_proj, s.prev_position)));
}
