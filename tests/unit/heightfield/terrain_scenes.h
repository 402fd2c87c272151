// Small terrain scenes for the height-field GI tests (unit and mirror): a height field as a terrain entity,
// an environment, optionally a sun, and a camera looking down on it.
#pragma once
#include <glm/gtc/quaternion.hpp>

#include "ecs/components/camera.h"
#include "ecs/components/directional_light.h"
#include "ecs/components/environment.h"
#include "ecs/components/transform.h"
#include "runtime/scene/loader_transform.h"
#include "runtime/scene/terrain.h"

namespace hftest {

struct TestSceneOptions {
    float cell = 1.0f;
    float height_scale = 1.0f;
    glm::vec3 albedo{0.6f};
    ecs::Environment::Kind env = ecs::Environment::Kind::uniform;
    glm::vec3 sky{1.0f};
    glm::vec3 ground{0.0f};
    bool sun = false;
    glm::vec3 sun_dir{-0.5f, -0.6f, 0.3f};   // direction the light travels
    float camera_height = 0.0f;              // 0: 1.2 x the terrain's extent above its centre
};

inline rt::Scene terrain_test_scene(rt::HeightFieldData heights, const TestSceneOptions& o = {}) {
    rt::Scene s;
    s.name = "terrain-test";
    const int w = heights.width, d = heights.depth;
    rt::TerrainDesc desc;
    desc.cell_size = o.cell;
    desc.height_scale = o.height_scale;
    desc.albedo = o.albedo;
    auto e = rt::add_terrain(s, std::move(heights), desc);
    (void)e;
    ecs::Entity env = s.registry.create();
    ecs::Environment en;
    en.kind = o.env;
    en.sky = o.sky;
    en.ground = o.ground;
    s.registry.emplace<ecs::Environment>(env, en);
    if (o.sun) {
        ecs::Entity sun = s.registry.create();
        ecs::Transform st;
        st.rotation = rt::loader::look_rotation(glm::dvec3(o.sun_dir));
        s.registry.emplace<ecs::Transform>(sun, st);
        s.registry.emplace<ecs::DirectionalLight>(sun, ecs::DirectionalLight{glm::vec3(2.0f), 0.0f});
    }
    const float ex = o.cell * float(w - 1), ez = o.cell * float(d - 1);
    ecs::Entity cam = s.registry.create();
    ecs::Transform ct;
    ct.position = glm::vec3(0.5f * ex, o.camera_height > 0.0f ? o.camera_height : 1.2f * std::max(ex, ez), 0.5f * ez);
    ct.rotation = rt::loader::look_rotation(glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1));
    s.registry.emplace<ecs::Transform>(cam, ct);
    ecs::Camera c;
    c.fov_y = 0.8f;
    c.z_near = 0.05f;
    c.z_far = 10.0f * std::max(ex, ez) + 100.0f;
    s.registry.emplace<ecs::Camera>(cam, c);
    s.camera = cam;
    return s;
}

}  // namespace hftest
