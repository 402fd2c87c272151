#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
#extension GL_EXT_control_flow_attributes : require
// VPL generation: one light path per invocation (shared/vpl_paths.h), closest hits through the GPU BVH; the
// VPL of (path, bounce) goes to its own slot, so the later compaction keeps a deterministic order. With
// write_empty (the persistent slots of lgh.update) slots a path does not fill hold an invalid VPL (NaN position,
// ignored by the LGH), so a slot range can feed the dynamic LGH update as it is; otherwise only the flags say which
// slots are filled. path_offset: the dispatch covers paths [path_offset, total_paths) (one emitter's paths when
// only it is regenerated).
#include "include/scene.glsl"
#include "shared/color.h"
#include "shared/ray.h"
#include "shared/surface.h"
#include "shared/vpl.h"
#include "shared/vpl_paths.h"

layout(local_size_x = 64) in;
SCENE_LIGHTS(1)
SCENE_POSITIONS(3)
SCENE_NORMALS(4)
SCENE_UVS(5)
SCENE_TRIANGLES(6)
SCENE_MESHES(7)
SCENE_INSTANCES(8)
SCENE_MATERIALS(9)
SCENE_TEXTURES(10)
SCENE_TEXELS(11)
#define BVH_BINDING 12
// A path traces at most 8 rays (render/vpl_plan.h): 8 x 4096 iterations stay below llvmpipe's loop cap.
#define BVH_MAX_ITERATIONS 4096u
#include "bvh/traverse.glsl"
#include "include/material.glsl"
#include "shared/dispatch.glsl"

layout(set = 0, binding = 2, scalar) readonly buffer EmitterBuf { GpuEmitter emitters[]; };
layout(set = 0, binding = 13, scalar) writeonly buffer SlotBuf { Vpl slots[]; };
layout(set = 0, binding = 14, std430) buffer FlagBuf { uint flags[]; };
layout(set = 0, binding = 15, std430) buffer Counters { uint bound_hits; } counters;
layout(push_constant) uniform Push {
    vec3 scene_center;
    float scene_radius;
    uint emitter_count;
    uint total_paths;
    uint seed;
    float ray_epsilon;
    uint path_offset;
    uint write_empty;
} pc;

void main() {
    uint path = pc.path_offset + linear_invocation_index();
    if (path >= pc.total_paths) return;
    uint e = 0u;
    for (uint i = 0u; i < pc.emitter_count; ++i)
        if (path >= emitters[i].first_path) e = i;
    GpuEmitter em = emitters[e];
    uint local_path = path - em.first_path;
    GpuLight light = lights[em.light];
    RngStream rng = rng_stream(hash3(pc.seed, em.seed, local_path));
    PathStart start = start_light_path(light, em.path_count, pc.scene_center, pc.scene_radius, rng);
    vec3 origin = start.origin;
    vec3 dir = start.direction;
    vec3 arriving = start.flux;
    // Every slot of this path is written: its flag says whether it holds a VPL.
    uint first = em.first_slot + local_path * em.max_bounces;
    Vpl empty;
    empty.position = vec3(uintBitsToFloat(0x7fc00000u));
    empty.slot = 0u;
    empty.normal = vec3(0.0);
    empty.emitter = e;
    empty.flux = vec3(0.0);
    empty.pad0 = 0u;
    for (uint b = 0u; b < em.max_bounces; ++b) {
        flags[first + b] = 0u;
        if (pc.write_empty != 0u) {
            empty.slot = first + b;
            slots[first + b] = empty;
        }
    }
    for (uint b = 0u; b < em.max_bounces; ++b) {
        Hit h = bvh_closest_hit(make_ray(origin, 0.0, dir, 3.0e38));
        if ((h.status & k_hit_status_bound) != 0u) atomicAdd(counters.bound_hits, 1u);
        if (h.prim == k_no_hit) break;
        GpuInstance inst = instances[h.instance];
        GpuMesh mesh = meshes[inst.mesh];
        uvec3 t = triangles[mesh.first_triangle + h.prim];
        uint vb = mesh.first_vertex;
        Surface s = resolve_surface(origin, dir, positions[vb + t.x], positions[vb + t.y], positions[vb + t.z],
                                    normals[vb + t.x], normals[vb + t.y], normals[vb + t.z],
                                    uvs[vb + t.x], uvs[vb + t.y], uvs[vb + t.z],
                                    inst.world, inst.world, inst.normal_matrix, h.instance, h.prim);
        vec3 albedo = material_albedo(materials[inst.material], s.uv);
        vec3 flux = vpl_flux_at_hit(arriving, albedo, light, b, s.t * length(dir));
        uint slot = em.first_slot + local_path * em.max_bounces + b;
        Vpl v;
        v.position = s.position;
        v.slot = slot;
        v.normal = s.normal;
        v.emitter = e;
        v.flux = flux;
        v.pad0 = 0u;
        // A VPL without light is no VPL: its slot stays empty (the compaction skips it by its flag, the dynamic
        // LGH update by its invalid position).
        if (luminance(flux) > 0.0) {
            slots[slot] = v;
            flags[slot] = 1u;
        }
        if (b + 1u >= em.max_bounces) break;
        float q = survival_probability(albedo, b);
        float u = rng_next(rng);
        if (q <= 0.0 || u >= q) break;
        arriving = flux / q;
        float u1 = rng_next(rng);
        float u2 = rng_next(rng);
        dir = to_world(sample_cosine_hemisphere(vec2(u1, u2)), s.normal);
        origin = offset_ray_origin(s.position, s.geo_normal, dir, pc.ray_epsilon);
    }
}
