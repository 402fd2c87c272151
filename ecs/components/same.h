// Whether two components hold the same values in every field a scene sets (padding and derived fields ignored):
// the scene saver writes an entity's component only where it differs from the base scene, and the editor's
// undo history rewrites only the components that differ.
#pragma once
#include "ecs/components/area_light.h"
#include "ecs/components/camera.h"
#include "ecs/components/directional_light.h"
#include "ecs/components/material.h"
#include "ecs/components/point_light.h"
#include "ecs/components/spot_light.h"
#include "ecs/components/terrain.h"
#include "ecs/components/transform.h"
#include "ecs/components/vpl_emitter.h"

namespace ecs {

inline bool same(const Transform& a, const Transform& b) {
    return a.position == b.position && a.rotation == b.rotation && a.scale == b.scale;
}
inline bool same(const PointLight& a, const PointLight& b) {
    return a.intensity == b.intensity && a.range == b.range && a.radius == b.radius;
}
inline bool same(const SpotLight& a, const SpotLight& b) {
    return a.intensity == b.intensity && a.range == b.range && a.inner_cone == b.inner_cone &&
           a.outer_cone == b.outer_cone && a.radius == b.radius;
}
inline bool same(const DirectionalLight& a, const DirectionalLight& b) {
    return a.irradiance == b.irradiance && a.angular_radius == b.angular_radius;
}
inline bool same(const AreaLight& a, const AreaLight& b) {
    return a.radiance == b.radiance && a.width == b.width && a.height == b.height && a.two_sided == b.two_sided;
}
inline bool same(const VplEmitter& a, const VplEmitter& b) {
    return a.light == b.light && a.path_budget == b.path_budget && a.max_bounces == b.max_bounces && a.seed == b.seed &&
           a.enabled == b.enabled;
}
inline bool same(const Material& a, const Material& b) {
    return a.albedo == b.albedo && a.emission == b.emission && a.albedo_texture == b.albedo_texture &&
           a.material_id == b.material_id;
}
inline bool same(const Camera& a, const Camera& b) {
    return a.fov_y == b.fov_y && a.z_near == b.z_near && a.z_far == b.z_far && a.aspect == b.aspect;
}
inline bool same(const Terrain& a, const Terrain& b) {
    return a.height_field == b.height_field && a.cell_size == b.cell_size && a.height_scale == b.height_scale;
}

}  // namespace ecs
