// render::api scenes: an rt::Scene is the ECS world the renderer draws (`scene.registry`, an ecs::Registry the
// engine's systems update) plus the assets its components refer to by handle (meshes, textures, height fields),
// the settings the scene chose and its active camera entity. Build one in code (components on
// scene.registry, meshes through scene.assets.add_mesh), or start from a built-in scene or a scene file.
// The functions are the runtime's own (namespace rt), named here so that the API is one include path.
#pragma once

#include "runtime/scene/builtin_arena.h"
#include "runtime/scene/builtin_scenes.h"
#include "runtime/scene/scene.h"
#include "runtime/scene/scene_file.h"

namespace render::api {

using rt::Scene;
// load_scene(name_or_path): a built-in scene by name ("cornell", "furnace", "sphere-on-plane", "arena",
// "terrain"), a JSON scene file (.json) or a glTF file (.gltf/.glb); errors name the file or scene and why.
using rt::load_scene;
// make_arena(ArenaOptions{point_lights, seed}): the `arena` game level with small coloured point lights on
// scripted orbits (rt::Orbit components), a sun, a moving ball and a camera path.
using rt::ArenaOptions;
using rt::make_arena;
// The names load_scene accepts as built-in scenes.
using rt::builtin_scene_names;

}  // namespace render::api
