#include "runtime/scene/terrain_scene.h"

#include "ecs/components/camera.h"
#include "ecs/components/directional_light.h"
#include "ecs/components/environment.h"
#include "ecs/components/transform.h"
#include "runtime/log.h"
#include "runtime/scene/loader_transform.h"
#include "runtime/scene/terrain.h"

namespace rt {

Scene make_terrain_scene(const TerrainSceneOptions& opt) {
    Scene s;
    s.name = "terrain";
    AnimatedTerrain anim;
    anim.base.seed = 7;
    anim.base.octaves = 7;
    anim.base.base_frequency = 2.5f;
    anim.base.ridge = 0.75f;
    anim.base.amplitude = 1.0f;
    anim.wave.seed = 19;
    anim.wave.octaves = 2;
    anim.wave.base_frequency = 1.5f;
    anim.wave.amplitude = 0.08f;
    anim.speed = 0.15f;
    HeightFieldData heights = animated_heights(anim, opt.samples, opt.samples, 0.0, "terrain-heights");
    TerrainDesc desc;
    desc.name = "terrain";
    desc.cell_size = opt.cell_size;
    desc.height_scale = opt.relief;
    desc.albedo = glm::vec3(0.55f, 0.5f, 0.42f);
    auto e = add_terrain(s, std::move(heights), desc);
    if (!e) {  // the generated field is always valid; keep the scene usable regardless
        log_error(e.error().message);
        return s;
    }
    if (opt.animated) s.registry.emplace<AnimatedTerrain>(*e, anim);

    ecs::Entity sky = s.registry.create();
    ecs::Environment env;
    env.kind = ecs::Environment::Kind::overcast;
    env.sky = glm::vec3(0.30f, 0.38f, 0.52f);
    env.ground = glm::vec3(0.0f);
    s.registry.emplace<ecs::Environment>(sky, env);
    s.registry.emplace<Name>(sky, Name{"sky"});

    const float extent = opt.cell_size * float(opt.samples - 1);
    if (opt.sun) {
        ecs::Entity sun = s.registry.create();
        ecs::Transform st;
        st.rotation = loader::look_rotation(glm::dvec3(-0.55, -0.42, 0.72));
        s.registry.emplace<ecs::Transform>(sun, st);
        s.registry.emplace<ecs::DirectionalLight>(sun, ecs::DirectionalLight{glm::vec3(2.6f, 2.4f, 2.1f), 0.0f});
        s.registry.emplace<Name>(sun, Name{"sun"});
    }

    ecs::Entity cam = s.registry.create();
    ecs::Transform ct;
    ct.position = glm::vec3(-0.04f * extent, 0.9f * opt.relief + 0.25f * extent, -0.04f * extent);
    const glm::vec3 target(0.52f * extent, 0.1f * opt.relief, 0.58f * extent);
    ct.rotation = loader::look_rotation(glm::dvec3(target - ct.position));
    s.registry.emplace<ecs::Transform>(cam, ct);
    ecs::Camera c;
    c.fov_y = 0.9f;
    c.z_near = 0.1f;
    c.z_far = 4.0f * extent + 10.0f * opt.relief;
    s.registry.emplace<ecs::Camera>(cam, c);
    s.registry.emplace<Name>(cam, Name{"camera"});
    s.camera = cam;
    return s;
}

}  // namespace rt
