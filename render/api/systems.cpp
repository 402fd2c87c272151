#include "render/api/systems.h"

#include "runtime/scene/animation.h"
#include "runtime/scene/terrain.h"

namespace render::api {

void add_scene_systems(ecs::Schedule& schedule, rt::Scene& scene) {
    schedule.add(ecs::Phase::update, "animate", rt::animate);
    schedule.add(ecs::Phase::update, "animate-terrain", rt::terrain_animation_system(scene));
}

}  // namespace render::api
