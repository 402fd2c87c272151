#include "runtime/scene/builtin_arena.h"

#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "ecs/components/camera.h"
#include "ecs/components/directional_light.h"
#include "ecs/components/material.h"
#include "ecs/components/mesh.h"
#include "ecs/components/point_light.h"
#include "ecs/components/transform.h"
#include "ecs/components/vpl_emitter.h"
#include "runtime/scene/animation.h"
#include "runtime/scene/loader_transform.h"
#include "runtime/scene/mesh_builder.h"
#include "shared/random.h"

namespace rt {
namespace {

glm::quat look_at_rotation(glm::vec3 from, glm::vec3 to) { return loader::look_rotation(glm::dvec3(to - from)); }

ecs::Entity add_static(Scene& s, MeshData mesh, glm::vec3 albedo) {
    ecs::Entity e = s.registry.create();
    const std::string name = mesh.name;
    s.registry.emplace<ecs::Transform>(e);
    s.registry.emplace<ecs::Mesh>(e, ecs::Mesh{s.assets.add_mesh(std::move(mesh))});
    ecs::Material m;
    m.albedo = albedo;
    m.material_id = static_cast<uint32_t>(s.registry.storage<ecs::Material>().size());
    s.registry.emplace<ecs::Material>(e, m);
    s.registry.emplace<Name>(e, Name{name});
    return e;
}

}  // namespace

Scene make_arena(const ArenaOptions& opt) {
    Scene s;
    s.name = "arena";
    const float half = 12.0f, wall_h = 3.0f;

    add_static(s, std::move(MeshBuilder("floor").grid(2.0f * half, 24, 0.0f)).build(), glm::vec3(0.55f, 0.52f, 0.48f));
    MeshBuilder walls("walls");
    walls.box({0, wall_h / 2, -half - 0.15f}, {2 * half + 0.6f, wall_h, 0.3f})
        .box({0, wall_h / 2, half + 0.15f}, {2 * half + 0.6f, wall_h, 0.3f})
        .box({-half - 0.15f, wall_h / 2, 0}, {0.3f, wall_h, 2 * half})
        .box({half + 0.15f, wall_h / 2, 0}, {0.3f, wall_h, 2 * half});
    add_static(s, std::move(walls).build(), glm::vec3(0.7f, 0.68f, 0.62f));
    MeshBuilder pillars("pillars");
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            pillars.box({-7.5f + 5.0f * i, wall_h / 2, -7.5f + 5.0f * j}, {0.6f, wall_h, 0.6f});
    add_static(s, std::move(pillars).build(), glm::vec3(0.6f, 0.6f, 0.65f));
    MeshBuilder corridor("corridor");
    corridor.box({-2.0f, 1.25f, 9.0f}, {0.25f, 2.5f, 5.0f}).box({2.0f, 1.25f, 9.0f}, {0.25f, 2.5f, 5.0f})
        .box({0.0f, 2.6f, 9.0f}, {4.25f, 0.2f, 5.0f});
    add_static(s, std::move(corridor).build(), glm::vec3(0.5f, 0.45f, 0.4f));
    MeshBuilder crates("crates");
    for (int i = 0; i < 24; ++i) {
        const uint32_t h = shared::hash2(opt.seed + 77u, static_cast<uint32_t>(i));
        const float x = -10.0f + 20.0f * shared::u32_to_unit(h), z = -10.0f + 14.0f * shared::u32_to_unit(shared::pcg_hash(h));
        const float size = 0.4f + 0.5f * shared::u32_to_unit(shared::pcg_hash(h + 1u));
        const float angle = 3.0f * shared::u32_to_unit(shared::pcg_hash(h + 2u));
        crates.box({x, size / 2, z}, glm::vec3(size), glm::angleAxis(angle, glm::vec3(0, 1, 0)));
    }
    add_static(s, std::move(crates).build(), glm::vec3(0.65f, 0.45f, 0.25f));

    // The moving rigid object: a sphere crossing the arena and back.
    ecs::Entity ball = add_static(s, std::move(MeshBuilder("ball").sphere(glm::vec3(0), 0.7f, 32, 16)).build(),
                                  glm::vec3(0.2f, 0.5f, 0.8f));
    KeyframeTrack ball_track;
    ball_track.loop = true;
    for (int k = 0; k <= 4; ++k) {
        Keyframe f;
        f.time = 2.5 * k;
        f.position = glm::vec3(k % 2 == 0 ? -8.0f : 8.0f, 0.7f, -2.0f + 0.5f * k);
        ball_track.keys.push_back(f);
    }
    s.registry.replace<ecs::Transform>(ball, ecs::Transform{ball_track.keys[0].position});
    s.registry.emplace<KeyframeTrack>(ball, ball_track);

    // Sun, low in the sky.
    ecs::Entity sun = s.registry.create();
    ecs::Transform st;
    st.rotation = look_at_rotation(glm::vec3(0), glm::vec3(0.5f, -0.6f, 0.35f));
    s.registry.emplace<ecs::Transform>(sun, st);
    s.registry.emplace<ecs::DirectionalLight>(sun, ecs::DirectionalLight{glm::vec3(2.5f, 2.3f, 2.0f), 0.0f});
    s.registry.emplace<Name>(sun, Name{"sun"});
    if (opt.sun_vpl_paths > 0) {   // the sun emits VPLs (indirect light through the VPLs' LGH)
        ecs::VplEmitter em;
        em.path_budget = opt.sun_vpl_paths;
        em.max_bounces = 2;
        em.seed = 7;
        s.registry.emplace<ecs::VplEmitter>(sun, em);
    }

    // Small coloured point lights on circular paths; the total power does not depend on their count.
    const float power_scale = opt.point_lights > 0 ? 300.0f / float(opt.point_lights) : 1.0f;
    for (uint32_t i = 0; i < opt.point_lights; ++i) {
        auto u = [&](uint32_t k) { return shared::u32_to_unit(shared::hash3(opt.seed, i, k)); };
        ecs::Entity e = s.registry.create();
        Orbit o;
        o.center = glm::vec3(-10.0f + 20.0f * u(0), 0.4f + 2.0f * u(1), -10.0f + 20.0f * u(2));
        o.radius = 0.3f + 1.5f * u(3);
        o.angular_speed = (u(4) < 0.5f ? -1.0f : 1.0f) * (0.3f + 1.2f * u(5));
        o.phase = 6.2831853f * u(6);
        o.bob_height = 0.2f * u(7);
        o.bob_speed = 1.0f + u(8);
        ecs::Transform t;
        t.position = evaluate(o, 0.0);
        s.registry.emplace<ecs::Transform>(e, t);
        s.registry.emplace<Orbit>(e, o);
        const glm::vec3 colour(0.3f + 0.7f * u(9), 0.3f + 0.7f * u(10), 0.3f + 0.7f * u(11));
        ecs::PointLight pl;
        pl.intensity = colour * (0.05f + 0.25f * u(12)) * power_scale;
        pl.range = opt.light_range;  // small lights: beyond 3 m (default) their light and shadow rays are left out
        s.registry.emplace<ecs::PointLight>(e, pl);
        s.registry.emplace<Name>(e, Name{str("light-", i)});
    }

    // Camera path: a loop around the arena looking at its centre.
    ecs::Entity cam = s.registry.create();
    KeyframeTrack path;
    path.loop = true;
    const int keys = 8;
    for (int k = 0; k <= keys; ++k) {
        const float a = 6.2831853f * float(k) / float(keys);
        Keyframe f;
        f.time = 2.5 * k;
        f.position = glm::vec3(9.0f * std::cos(a), 2.2f, 9.0f * std::sin(a));
        f.rotation = look_at_rotation(f.position, glm::vec3(0, 0.8f, 0));
        path.keys.push_back(f);
    }
    ecs::Transform ct;
    ct.position = path.keys[0].position;
    ct.rotation = path.keys[0].rotation;
    s.registry.emplace<ecs::Transform>(cam, ct);
    s.registry.emplace<KeyframeTrack>(cam, path);
    ecs::Camera c;
    c.fov_y = 1.1f;
    c.z_near = 0.05f;
    c.z_far = 100.0f;
    s.registry.emplace<ecs::Camera>(cam, c);
    s.registry.emplace<Name>(cam, Name{"camera"});
    s.camera = cam;
    return s;
}

ArenaOptions arena_options(const Settings& settings) {
    ArenaOptions o;
    o.point_lights = static_cast<uint32_t>(settings.integer("arena.lights"));
    o.light_range = static_cast<float>(settings.real("arena.light_range"));
    o.sun_vpl_paths = static_cast<uint32_t>(settings.integer("arena.sun_vpls"));
    return o;
}

}  // namespace rt
