// FrameSnapshot: the immutable input of one frame, extracted from the ECS world once per frame. It is the
// ONLY input of both the GPU frame graph and the CPU mirror (DESIGN.md §2): no pass reads the registry.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "ecs/entity.h"
#include "render/snapshot/terrain_snapshot.h"
#include "runtime/scene/scene.h"
#include "runtime/settings.h"
#include "shared/camera.h"
#include "shared/scene_types.h"

namespace render {

struct Bounds {
    glm::vec3 min{0.0f}, max{0.0f};
    bool empty = true;
    void extend(glm::vec3 p);
    glm::vec3 center() const { return (min + max) * 0.5f; }
    float radius() const;  // half the diagonal (0 when empty)
};

// An emitter of virtual point lights, resolved to the light it belongs to.
struct EmitterSnapshot {
    uint32_t light = 0;        // index into FrameSnapshot::lights
    uint32_t path_budget = 0;  // light paths launched
    uint32_t max_bounces = 3;
    uint32_t seed = 0;
    ecs::Entity entity = ecs::null;
};

// What changed since the previous snapshot of the same Extractor (all true on the first frame).
struct ChangeFlags {
    bool geometry = true;    // meshes or instances (transforms) or materials
    bool lights = true;      // any analytic light
    bool emitters = true;    // any VPL emitter (or the lights they belong to)
    bool camera = true;
    bool settings = true;
    bool any_vpl_input() const { return geometry || emitters; }
};

struct FrameSnapshot {
    uint64_t frame = 0;            // frame index (0 = first)
    double time = 0.0;             // seconds of scene animation
    uint32_t seed = 0;             // base seed of every counter-based random number this frame
    int width = 0, height = 0;     // output size
    rt::Settings settings;         // scene settings with the command line's on top

    shared::GpuCamera camera{};
    glm::mat4 view{1.0f}, proj{1.0f};
    glm::vec3 camera_forward{0.0f, 0.0f, -1.0f};

    std::vector<std::shared_ptr<const rt::MeshData>> meshes;       // by mesh handle
    std::vector<std::shared_ptr<const rt::TextureData>> textures;  // by texture handle
    std::vector<shared::GpuInstance> instances;
    std::vector<shared::GpuMaterial> materials;
    std::vector<shared::GpuLight> lights;
    std::vector<ecs::Entity> light_entities;    // parallel to lights
    std::vector<EmitterSnapshot> emitters;

    Bounds scene_bounds;           // world bounds of all instances
    float scene_radius = 1.0f;     // bounding-sphere radius (never below a small minimum)
    float ray_epsilon = 1e-4f;     // shadow-ray origin offset, a fraction of the scene radius

    // Height-field terrains and the environment light (terrain_snapshot.h; extract_terrain.cpp, issue H1).
    std::vector<TerrainSnapshot> terrains;
    EnvironmentSnapshot environment;

    ChangeFlags changed;
    uint64_t geometry_version = 0;  // bumps whenever `changed.geometry`
    uint64_t light_version = 0;     // bumps whenever `changed.lights`
    uint64_t emitter_version = 0;   // bumps whenever `changed.emitters`

    // Resolved settings the passes read.
    std::string gi() const { return settings.choice("gi"); }
};

}  // namespace render
