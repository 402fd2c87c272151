#include "runtime/scene/scene_build.h"

#include "ecs/components/camera.h"
#include "ecs/components/material.h"
#include "ecs/components/mesh.h"
#include "ecs/components/transform.h"
#include "runtime/scene/loader_transform.h"

namespace rt {

ecs::Entity add_mesh_entity(Scene& s, MeshData mesh, glm::vec3 albedo, glm::vec3 emission) {
    ecs::Entity e = s.registry.create();
    const std::string name = mesh.name;
    const uint32_t handle = s.assets.add_mesh(std::move(mesh));
    s.registry.emplace<ecs::Transform>(e);
    s.registry.emplace<ecs::Mesh>(e, ecs::Mesh{handle});
    ecs::Material m;
    m.albedo = albedo;
    m.emission = emission;
    m.material_id = static_cast<uint32_t>(s.registry.storage<ecs::Material>().size());
    s.registry.emplace<ecs::Material>(e, m);
    s.registry.emplace<Name>(e, Name{name});
    return e;
}

ecs::Entity add_camera(Scene& s, glm::vec3 position, glm::vec3 target, float fov_y, float z_near, float z_far) {
    ecs::Entity e = s.registry.create();
    ecs::Transform t;
    t.position = position;
    t.rotation = loader::look_rotation(glm::dvec3(target - position), glm::dvec3(0.0, 1.0, 0.0));
    s.registry.emplace<ecs::Transform>(e, t);
    ecs::Camera c;
    c.fov_y = fov_y;
    c.z_near = z_near;
    c.z_far = z_far;
    s.registry.emplace<ecs::Camera>(e, c);
    s.registry.emplace<Name>(e, Name{"camera"});
    s.camera = e;
    return e;
}

}  // namespace rt
