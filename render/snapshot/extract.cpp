#include "render/snapshot/extract.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/matrix.hpp>

#include "ecs/components/area_light.h"
#include "ecs/components/camera.h"
#include "ecs/components/directional_light.h"
#include "ecs/components/material.h"
#include "ecs/components/mesh.h"
#include "ecs/components/point_light.h"
#include "ecs/components/spot_light.h"
#include "ecs/components/transform.h"
#include "ecs/components/vpl_emitter.h"
#include "shared/random.h"

namespace render {
namespace {

glm::vec3 finite_or(glm::vec3 v, glm::vec3 fallback) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) ? v : fallback;
}

// World matrix of a light or camera: position and rotation, scale ignored (conventions.h).
glm::mat4 rigid_matrix(const ecs::Transform& t) {
    glm::mat4 m = glm::mat4_cast(glm::normalize(t.rotation));
    m[3] = glm::vec4(t.position, 1.0f);
    return m;
}

}  // namespace

void Bounds::extend(glm::vec3 p) {
    if (empty) {
        min = max = p;
        empty = false;
    } else {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
}

float Bounds::radius() const { return empty ? 0.0f : 0.5f * glm::length(max - min); }

rt::Result<FrameSnapshot> Extractor::extract(const rt::Scene& scene, const ExtractRequest& req) {
    const ecs::Registry& reg = scene.registry;
    FrameSnapshot s;
    s.frame = req.frame;
    s.time = req.time;
    s.width = req.width;
    s.height = req.height;
    if (req.width <= 0 || req.height <= 0)
        return rt::Error{rt::str(scene.name, ": output size ", req.width, "x", req.height, " is empty")};
    s.settings = scene.settings;
    s.settings.merge(req.overrides);
    s.seed = shared::hash2(static_cast<uint32_t>(s.settings.integer("seed")), static_cast<uint32_t>(req.frame));

    // --- camera
    if (!reg.valid(scene.camera) || !reg.all_of<ecs::Camera, ecs::Transform>(scene.camera))
        return rt::Error{rt::str(scene.name, ": the scene has no camera")};
    const ecs::Camera& cam = reg.get<ecs::Camera>(scene.camera);
    const ecs::Transform& cam_tf = reg.get<ecs::Transform>(scene.camera);
    const float aspect = cam.aspect_for(float(req.width), float(req.height));
    if (!(cam.fov_y > 0.0f && cam.fov_y < 3.14f) || !(cam.z_near > 0.0f) || !(cam.z_far > cam.z_near))
        return rt::Error{rt::str(scene.name, ": camera: fov_y ", cam.fov_y, ", near ", cam.z_near, ", far ", cam.z_far,
                                 " (need 0 < fov < pi, 0 < near < far)")};
    const glm::mat4 cam_world = rigid_matrix(cam_tf);
    s.view = glm::inverse(cam_world);
    s.proj = glm::perspective(cam.fov_y, aspect, cam.z_near, cam.z_far);
    s.proj[1][1] *= -1.0f;  // Vulkan clip space: +y down
    const glm::mat4 view_proj = s.proj * s.view;
    s.camera.view_proj = view_proj;
    s.camera.inv_view_proj = glm::inverse(view_proj);
    s.camera.prev_view_proj = first_ ? view_proj : prev_view_proj_;
    s.camera.position = cam_tf.position;
    s.camera.size = glm::vec2(float(req.width), float(req.height));
    s.camera.z_near = cam.z_near;
    s.camera.z_far = cam.z_far;
    s.camera_forward = cam_tf.forward();

    // --- change flags (one registry tick per change: compare with what this extractor saw last frame)
    const uint64_t since = seen_tick_;
    auto changed = [&](auto tag) {
        using T = decltype(tag);
        return first_ || reg.storage_version<T>() > since;
    };
    bool geometry = changed(ecs::Mesh{}) || changed(ecs::Material{});
    bool lights = changed(ecs::PointLight{}) || changed(ecs::SpotLight{}) || changed(ecs::DirectionalLight{}) ||
                  changed(ecs::AreaLight{});
    bool emitters = changed(ecs::VplEmitter{});
    bool camera = first_ || reg.changed_since<ecs::Transform>(scene.camera, since) ||
                  reg.changed_since<ecs::Camera>(scene.camera, since);

    // --- geometry
    s.meshes = scene.assets.meshes;
    s.textures = scene.assets.textures;
    if (s.meshes.size() != prev_mesh_count_) geometry = true;
    prev_mesh_revisions_.resize(s.meshes.size(), ~0u);
    for (size_t i = 0; i < s.meshes.size(); ++i)
        if (s.meshes[i] && s.meshes[i]->revision != prev_mesh_revisions_[i]) {
            geometry = true;
            prev_mesh_revisions_[i] = s.meshes[i]->revision;
        }
    prev_mesh_count_ = s.meshes.size();

    std::unordered_map<uint32_t, glm::mat4> world_now;
    for (auto [e, mesh, tf, mat] : reg.view<ecs::Mesh, ecs::Transform, ecs::Material>().each()) {
        if (mesh.geometry == ecs::no_handle) continue;
        if (mesh.geometry >= s.meshes.size() || !s.meshes[mesh.geometry])
            return rt::Error{rt::str(scene.name, ": entity ", ecs::to_index(e), " refers to mesh ", mesh.geometry,
                                     " of ", s.meshes.size())};
        if (reg.changed_since<ecs::Transform>(e, since)) geometry = true;
        shared::GpuInstance inst{};
        inst.world = tf.matrix();
        const uint32_t key = static_cast<uint32_t>(e);
        auto prev = prev_world_.find(key);
        inst.prev_world = prev != prev_world_.end() ? prev->second : inst.world;
        inst.normal_matrix = glm::mat4(glm::transpose(glm::inverse(glm::mat3(inst.world))));
        inst.mesh = mesh.geometry;
        inst.material = static_cast<uint32_t>(s.materials.size());
        inst.entity = key;
        world_now[key] = inst.world;
        shared::GpuMaterial m{};
        m.albedo = glm::clamp(finite_or(mat.albedo, glm::vec3(0.0f)), glm::vec3(0.0f), glm::vec3(1.0f));
        m.emission = glm::max(finite_or(mat.emission, glm::vec3(0.0f)), glm::vec3(0.0f));
        m.texture = mat.albedo_texture != ecs::no_handle && mat.albedo_texture < s.textures.size()
                        ? mat.albedo_texture
                        : shared::k_no_texture;
        s.materials.push_back(m);
        s.instances.push_back(inst);
        const rt::MeshData& md = *s.meshes[mesh.geometry];
        for (const glm::vec3& p : md.positions) s.scene_bounds.extend(glm::vec3(inst.world * glm::vec4(p, 1.0f)));
    }
    if (world_now.size() != prev_world_.size()) geometry = true;
    prev_world_ = std::move(world_now);

    // --- lights
    auto light_moved = [&](ecs::Entity e) { return reg.changed_since<ecs::Transform>(e, since); };
    for (auto [e, l, tf] : reg.view<ecs::PointLight, ecs::Transform>().each()) {
        if (light_moved(e)) lights = true;
        shared::GpuLight g{};
        g.kind = shared::k_light_point;
        g.position = tf.position;
        g.color = l.intensity;
        g.range = l.range;
        s.lights.push_back(g);
        s.light_entities.push_back(e);
    }
    for (auto [e, l, tf] : reg.view<ecs::SpotLight, ecs::Transform>().each()) {
        if (light_moved(e)) lights = true;
        shared::GpuLight g{};
        g.kind = shared::k_light_spot;
        g.position = tf.position;
        g.direction = tf.forward();
        g.color = l.intensity;
        g.range = l.range;
        g.cos_inner = std::cos(l.inner_cone);
        g.cos_outer = std::cos(l.outer_cone);
        s.lights.push_back(g);
        s.light_entities.push_back(e);
    }
    for (auto [e, l, tf] : reg.view<ecs::DirectionalLight, ecs::Transform>().each()) {
        if (light_moved(e)) lights = true;
        shared::GpuLight g{};
        g.kind = shared::k_light_directional;
        g.direction = tf.forward();
        g.color = l.irradiance;
        s.lights.push_back(g);
        s.light_entities.push_back(e);
    }
    for (auto [e, l, tf] : reg.view<ecs::AreaLight, ecs::Transform>().each()) {
        if (light_moved(e)) lights = true;
        shared::GpuLight g{};
        g.kind = shared::k_light_area;
        g.position = tf.position;
        g.direction = tf.forward();
        g.axis_u = tf.right() * (0.5f * l.width);
        g.axis_v = tf.up() * (0.5f * l.height);
        g.color = l.radiance;
        g.two_sided = l.two_sided ? 1u : 0u;
        s.lights.push_back(g);
        s.light_entities.push_back(e);
    }

    // --- VPL emitters
    for (auto [e, em] : reg.view<ecs::VplEmitter>().each()) {
        if (!em.enabled) continue;
        const ecs::Entity light = em.light == ecs::null ? e : em.light;
        auto it = std::find(s.light_entities.begin(), s.light_entities.end(), light);
        if (it == s.light_entities.end())
            return rt::Error{rt::str(scene.name, ": VPL emitter on entity ", ecs::to_index(e),
                                     " belongs to no light (entity ", ecs::to_index(light), ")")};
        EmitterSnapshot es;
        es.light = static_cast<uint32_t>(it - s.light_entities.begin());
        es.path_budget = em.path_budget;
        es.max_bounces = em.max_bounces;
        es.seed = em.seed;
        es.entity = e;
        s.emitters.push_back(es);
    }
    // An emitter's VPLs change when its light does.
    if (lights && !s.emitters.empty()) emitters = true;

    // --- terrains and the environment light (height-field GI: extract_terrain.cpp)
    GL_TRY(extract_terrain(scene, since, first_, s));

    s.scene_radius = std::max(s.scene_bounds.radius(), 1e-3f);
    s.ray_epsilon = 1e-4f * s.scene_radius;

    const auto settings_now = s.settings.effective_values();
    const bool settings_changed = first_ || settings_now != prev_settings_;
    prev_settings_ = settings_now;

    s.changed.geometry = geometry;
    s.changed.lights = lights;
    s.changed.emitters = emitters;
    s.changed.camera = camera;
    s.changed.settings = settings_changed;
    if (geometry) ++geometry_version_;
    if (lights) ++light_version_;
    if (emitters) ++emitter_version_;
    s.geometry_version = geometry_version_;
    s.light_version = light_version_;
    s.emitter_version = emitter_version_;

    prev_view_proj_ = view_proj;
    seen_tick_ = reg.tick();
    first_ = false;
    return s;
}

}  // namespace render
