#include "runtime/scene/builtin_scenes.h"

#include <glm/gtc/quaternion.hpp>

#include "ecs/components/area_light.h"
#include "ecs/components/camera.h"
#include "ecs/components/directional_light.h"
#include "ecs/components/material.h"
#include "ecs/components/mesh.h"
#include "ecs/components/point_light.h"
#include "ecs/components/transform.h"
#include "ecs/components/vpl_emitter.h"
#include "runtime/scene/builtin_arena.h"
#include "runtime/scene/loader_transform.h"
#include "runtime/scene/mesh_builder.h"
#include "runtime/scene/spectrum.h"
#include "runtime/scene/scene_build.h"
#include "runtime/scene/terrain_scene.h"

namespace rt {
namespace {

glm::quat look_rotation(glm::vec3 forward, glm::vec3 up = {0, 1, 0}) {
    return loader::look_rotation(glm::dvec3(forward), glm::dvec3(up));
}

// The Cornell box as measured (https://www.graphics.cornell.edu/online/box/data.html), millimetres -> metres.
// Albedos are the RGB values of McGuire's CornellBox-Original, derived from the measured reflectances; the
// light's published emission spectrum (400: 0, 500: 8, 600: 15.6, 700: 18.4) is converted with the CIE
// colour-matching functions (spectrum.h).
Scene make_cornell() {
    Scene s;
    s.name = "cornell";
    auto mm = [](float x, float y, float z) { return glm::vec3(x, y, z) * 0.001f; };
    const glm::vec3 white(0.725f, 0.71f, 0.68f), red(0.63f, 0.065f, 0.05f), green(0.14f, 0.45f, 0.091f);

    add_mesh_entity(s, std::move(MeshBuilder("floor").quad(mm(552.8f, 0, 0), mm(0, 0, 0), mm(0, 0, 559.2f),
                                                           mm(549.6f, 0, 559.2f))).build(), white);
    add_mesh_entity(s, std::move(MeshBuilder("ceiling").quad(mm(556, 548.8f, 0), mm(556, 548.8f, 559.2f),
                                                             mm(0, 548.8f, 559.2f), mm(0, 548.8f, 0))).build(), white);
    add_mesh_entity(s, std::move(MeshBuilder("back-wall").quad(mm(549.6f, 0, 559.2f), mm(0, 0, 559.2f),
                                                               mm(0, 548.8f, 559.2f), mm(556, 548.8f, 559.2f))).build(),
                    white);
    add_mesh_entity(s, std::move(MeshBuilder("right-wall").quad(mm(0, 0, 559.2f), mm(0, 0, 0), mm(0, 548.8f, 0),
                                                                mm(0, 548.8f, 559.2f))).build(), green);
    add_mesh_entity(s, std::move(MeshBuilder("left-wall").quad(mm(552.8f, 0, 0), mm(549.6f, 0, 559.2f),
                                                               mm(556, 548.8f, 559.2f), mm(556, 548.8f, 0))).build(),
                    red);
    const glm::vec3 short_block[4] = {mm(130, 0, 65), mm(82, 0, 225), mm(240, 0, 272), mm(290, 0, 114)};
    add_mesh_entity(s, std::move(MeshBuilder("short-block").block(short_block, 0.165f)).build(), white);
    const glm::vec3 tall_block[4] = {mm(423, 0, 247), mm(265, 0, 296), mm(314, 0, 456), mm(472, 0, 406)};
    add_mesh_entity(s, std::move(MeshBuilder("tall-block").block(tall_block, 0.330f)).build(), white);

    // The light: 130 x 105 mm centred under the ceiling, emitting downward. Its visible surface is a black
    // emissive quad 0.5 mm below the ceiling, so the camera sees it and light paths stop there.
    const glm::vec3 light_radiance = spectrum_to_rgb({{400, 0.0f}, {500, 8.0f}, {600, 15.6f}, {700, 18.4f}});
    const float y = 0.5483f;
    add_mesh_entity(s, std::move(MeshBuilder("light").quad(mm(343, 0, 227) + glm::vec3(0, y, 0),
                                                           mm(343, 0, 332) + glm::vec3(0, y, 0),
                                                           mm(213, 0, 332) + glm::vec3(0, y, 0),
                                                           mm(213, 0, 227) + glm::vec3(0, y, 0))).build(),
                    glm::vec3(0.0f), light_radiance);
    ecs::Entity light = s.registry.create();
    ecs::Transform lt;
    lt.position = glm::vec3(0.278f, y - 0.0001f, 0.2795f);
    lt.rotation = look_rotation(glm::vec3(0, -1, 0), glm::vec3(0, 0, 1));
    s.registry.emplace<ecs::Transform>(light, lt);
    ecs::AreaLight al;
    al.radiance = light_radiance;
    al.width = 0.130f;
    al.height = 0.105f;
    s.registry.emplace<ecs::AreaLight>(light, al);
    s.registry.emplace<Name>(light, Name{"ceiling-light"});
    // Indirect light: 33,334 paths of up to 3 bounces, 100,002 VPL slots (DESIGN.md §12: 100K for cornell).
    ecs::VplEmitter emitter;
    emitter.path_budget = 33334;
    emitter.max_bounces = 3;
    s.registry.emplace<ecs::VplEmitter>(light, emitter);

    // The published camera: at (278, 273, -800) mm looking down +z, 35 mm lens on a 25 mm film.
    add_camera(s, mm(278, 273, -800), mm(278, 273, 0), 2.0f * std::atan(12.5f / 35.0f), 0.01f, 10.0f);
    return s;
}

// A closed sphere of albedo 0.5 and radius 1 with a point light of intensity π W/sr at its centre: the
// irradiance on the wall is π W/m², so the direct radiance is 0.5 · π / π = 0.5 W/(m²·sr) everywhere, and with
// every bounce 0.5 / (1 - 0.5) = 1.
Scene make_furnace() {
    Scene s;
    s.name = "furnace";
    add_mesh_entity(s, std::move(MeshBuilder("sphere").sphere(glm::vec3(0), 1.0f, 128, 64, true)).build(),
                    glm::vec3(0.5f));
    ecs::Entity light = s.registry.create();
    s.registry.emplace<ecs::Transform>(light);
    ecs::PointLight pl;
    pl.intensity = glm::vec3(3.14159265358979f);
    s.registry.emplace<ecs::PointLight>(light, pl);
    s.registry.emplace<Name>(light, Name{"centre-light"});
    add_camera(s, glm::vec3(0.0f, 0.0f, 0.3f), glm::vec3(0.0f, -0.2f, -1.0f), 1.3f, 0.01f, 10.0f);
    return s;
}

Scene make_sphere_on_plane() {
    Scene s;
    s.name = "sphere-on-plane";
    add_mesh_entity(s, std::move(MeshBuilder("ground").grid(12.0f, 4, 0.0f)).build(), glm::vec3(0.8f));
    add_mesh_entity(s, std::move(MeshBuilder("sphere").sphere(glm::vec3(0, 1, 0), 1.0f, 64, 32)).build(),
                    glm::vec3(0.8f, 0.35f, 0.2f));
    ecs::Entity sun = s.registry.create();
    ecs::Transform st;
    st.rotation = look_rotation(glm::vec3(-0.4f, -1.0f, -0.3f));
    s.registry.emplace<ecs::Transform>(sun, st);
    s.registry.emplace<ecs::DirectionalLight>(sun, ecs::DirectionalLight{glm::vec3(2.0f, 1.9f, 1.7f), 0.0f});
    s.registry.emplace<Name>(sun, Name{"sun"});
    ecs::Entity lamp = s.registry.create();
    ecs::Transform pt;
    pt.position = glm::vec3(2.2f, 2.5f, 1.8f);
    s.registry.emplace<ecs::Transform>(lamp, pt);
    ecs::PointLight pl;
    pl.intensity = glm::vec3(3.0f, 4.0f, 6.0f);
    s.registry.emplace<ecs::PointLight>(lamp, pl);
    s.registry.emplace<Name>(lamp, Name{"lamp"});
    add_camera(s, glm::vec3(0.0f, 2.6f, 6.0f), glm::vec3(0.0f, 0.8f, 0.0f), 0.8f, 0.05f, 100.0f);
    return s;
}

}  // namespace

std::vector<std::string> builtin_scene_names() {
    return {"cornell", "furnace", "sphere-on-plane", "arena", "terrain"};
}

Result<Scene> make_builtin_scene(std::string_view name) {
    if (name == "cornell") return make_cornell();
    if (name == "furnace") return make_furnace();
    if (name == "sphere-on-plane") return make_sphere_on_plane();
    if (name == "arena") return make_arena(ArenaOptions{});
    if (name == "terrain") return make_terrain_scene(TerrainSceneOptions{});
    std::string names;
    for (const std::string& n : builtin_scene_names()) names += (names.empty() ? "" : ", ") + n;
    return Error{str("unknown built-in scene '", name, "' (built-in scenes: ", names, ")")};
}

Result<Scene> make_builtin_scene(std::string_view name, const Settings& settings) {
    if (name != "arena") return make_builtin_scene(name);
    Scene s = make_arena(arena_options(settings));
    for (const char* key : {"arena.lights", "arena.light_range", "arena.sun_vpls"})
        if (settings.is_set(key)) GL_TRY(s.settings.set(key, settings.text(key), "built-in scene"));
    return s;
}

}  // namespace rt
