// Building scenes in code (the built-in scenes, tests): a mesh entity with a diffuse material, a camera.
#pragma once
#include <glm/glm.hpp>

#include "runtime/scene/mesh_builder.h"
#include "runtime/scene/scene.h"

namespace rt {

// A mesh entity at the origin with a diffuse material (its material id = the materials so far).
ecs::Entity add_mesh_entity(Scene& s, MeshData mesh, glm::vec3 albedo, glm::vec3 emission = glm::vec3(0.0f));

// The scene's camera at `position` looking at `target` (vertical field of view in radians).
ecs::Entity add_camera(Scene& s, glm::vec3 position, glm::vec3 target, float fov_y, float z_near, float z_far);

}  // namespace rt
