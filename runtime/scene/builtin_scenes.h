// Built-in scenes, generated in code (no assets to download):
//   cornell          the Cornell box from its published measurements (metres), ceiling light as an AreaLight
//   furnace          a closed diffuse sphere (albedo 0.5, radius 1) around a point light of intensity π W/sr:
//                    direct radiance 0.5 everywhere, 1.0 with all bounces
//   sphere-on-plane  a sphere on a ground plane under a sun and a point light (direct-light checks)
//   arena            a small game level: floor, walls, pillars, a corridor, a sun, a few hundred small
//                    coloured point lights moving on scripted paths, one moving object and a camera path
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "runtime/error.h"
#include "runtime/scene/scene.h"

namespace rt {

Result<Scene> make_builtin_scene(std::string_view name);
// With settings that shape a built-in scene as it is made (the arena's `arena.lights`, `arena.light_range`,
// `arena.sun_vpls`); the others ignore them. The explicitly set ones are kept in the scene's settings.
Result<Scene> make_builtin_scene(std::string_view name, const Settings& settings);
std::vector<std::string> builtin_scene_names();

}  // namespace rt
