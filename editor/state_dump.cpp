#include "editor/state_dump.h"

#include <nlohmann/json.hpp>

#include "ecs/components/area_light.h"
#include "ecs/components/camera.h"
#include "ecs/components/directional_light.h"
#include "ecs/components/material.h"
#include "ecs/components/mesh.h"
#include "ecs/components/point_light.h"
#include "ecs/components/spot_light.h"
#include "ecs/components/terrain.h"
#include "ecs/components/transform.h"
#include "ecs/components/vpl_emitter.h"
#include "runtime/scene/scene.h"

namespace editor {

namespace {

using nlohmann::json;

json vec(const glm::vec3& v) { return json::array({v.x, v.y, v.z}); }

std::string name_of(const rt::Scene& s, ecs::Entity e) {
    if (e == ecs::null || !s.registry.valid(e)) return "";
    if (const rt::Name* n = s.registry.try_get<rt::Name>(e)) return n->value;
    return "#" + std::to_string(ecs::to_index(e));
}

}  // namespace

std::string dump_ecs_state(const rt::Scene& s) {
    const ecs::Registry& r = s.registry;
    json entities = json::object();
    r.each_entity([&](ecs::Entity e) {
        json c = json::object();
        if (const auto* t = r.try_get<ecs::Transform>(e)) {
            // The rotation as the directions of its axes: a quaternion and its negation are the same rotation.
            c["Transform"] = {{"position", vec(t->position)}, {"forward", vec(t->forward())}, {"up", vec(t->up())},
                              {"scale", vec(t->scale)}};
        }
        if (const auto* m = r.try_get<ecs::Mesh>(e)) c["Mesh"] = {{"geometry", m->geometry}};
        if (const auto* m = r.try_get<ecs::Material>(e))
            c["Material"] = {{"albedo", vec(m->albedo)}, {"emission", vec(m->emission)},
                             {"albedo_texture", m->albedo_texture}, {"material_id", m->material_id}};
        if (const auto* k = r.try_get<ecs::Camera>(e))
            c["Camera"] = {{"fov_y", k->fov_y}, {"z_near", k->z_near}, {"z_far", k->z_far}, {"aspect", k->aspect}};
        if (const auto* l = r.try_get<ecs::PointLight>(e))
            c["PointLight"] = {{"intensity", vec(l->intensity)}, {"range", l->range}, {"radius", l->radius}};
        if (const auto* l = r.try_get<ecs::SpotLight>(e))
            c["SpotLight"] = {{"intensity", vec(l->intensity)}, {"range", l->range}, {"inner_cone", l->inner_cone},
                              {"outer_cone", l->outer_cone}, {"radius", l->radius}};
        if (const auto* l = r.try_get<ecs::DirectionalLight>(e))
            c["DirectionalLight"] = {{"irradiance", vec(l->irradiance)}, {"angular_radius", l->angular_radius}};
        if (const auto* l = r.try_get<ecs::AreaLight>(e))
            c["AreaLight"] = {{"radiance", vec(l->radiance)}, {"width", l->width}, {"height", l->height},
                              {"two_sided", l->two_sided}};
        if (const auto* v = r.try_get<ecs::VplEmitter>(e))
            c["VplEmitter"] = {{"light", name_of(s, v->light)}, {"path_budget", v->path_budget},
                               {"max_bounces", v->max_bounces}, {"seed", v->seed}, {"enabled", v->enabled}};
        if (const auto* t = r.try_get<ecs::Terrain>(e))
            c["Terrain"] = {{"height_field", t->height_field}, {"cell_size", t->cell_size},
                            {"height_scale", t->height_scale}};
        entities[name_of(s, e)] = std::move(c);
    });
    json settings = json::object();
    for (const auto& [k, v] : s.settings.explicit_values()) settings[k] = v;
    json out = {{"camera", name_of(s, s.camera)}, {"entities", std::move(entities)}, {"settings", std::move(settings)}};
    return out.dump(1);
}

}  // namespace editor
