// render::api systems: the update-phase ECS systems that animate a scene the way `gridlight render` does —
// keyframe tracks and orbits (rt::animate: the arena's moving lights, ball and camera path) and animated
// terrain. An engine adds them to its own ecs::Schedule beside its game systems:
//
//     ecs::Schedule schedule;
//     schedule.add(ecs::Phase::update, "game", my_game_system);
//     render::api::add_scene_systems(schedule, scene);
//     schedule.run(ecs::Phase::update, scene.registry, ctx);
#pragma once
#include "ecs/schedule.h"

namespace rt {
struct Scene;
}

namespace render::api {

// Appends "animate" and "animate-terrain" to the update phase. The terrain system keeps a reference to
// `scene` (it updates its height-field assets): the scene must outlive the schedule's use of it.
void add_scene_systems(ecs::Schedule& schedule, rt::Scene& scene);

}  // namespace render::api
