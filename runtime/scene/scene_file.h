// JSON scene files: a glTF file or a built-in scene plus what glTF cannot say (area lights, VPL emitters,
// camera, render settings, animation) and overrides of the base scene's entities by name. The editor
// saves this format. Units as everywhere (DESIGN.md §6): metres, W/sr, W/m², W/(m²·sr); angles in degrees.
//
//   {
//     "version": 1,                                 optional; 1 is the only version
//     "gltf": "models/room.gltf",                   exactly one of "gltf" (relative to this file) ...
//     "builtin": "cornell",                         ... or "builtin" (builtin_scenes.h)
//     "radiometric": false,                         gltf only: KHR_lights_punctual values are W/sr, W/m²
//     "frame_seconds": 0.0333,                      length of an animation frame step, s
//     "camera": {"name", "position": [x,y,z], "look_at": [x,y,z] | "direction" | "rotation_euler_degrees",
//                "up", "fov_y_degrees", "near", "far", "aspect"},
//     "lights": [{"name", "type": "point" | "spot" | "directional" | "area",
//                 "position", "direction" | "look_at" | "rotation_euler_degrees", "up",
//                 "intensity" (point, spot: W/sr) | "irradiance" (directional: W/m²) | "radiance" (area: W/(m²·sr)),
//                     as [r,g,b] or a scalar, times "color" [r,g,b] if given,
//                 "range", "radius" (point, spot), "inner_cone_degrees", "outer_cone_degrees" (spot),
//                 "angular_radius_degrees" (directional), "width", "height", "two_sided" (area),
//                 "vpl_emitter": {"paths": 1024, "max_bounces": 3, "seed": 0, "enabled": true}}],
//     "overrides": {"<entity name>": {"position", "rotation_euler_degrees" | "direction" | "look_at", "up",
//                 "scale", "albedo", "emission", the light keys above, "fov_y_degrees", "near", "far", "aspect",
//                 "vpl_emitter": {...} | null (removes it), "name" (renames), "removed": true}},
//     "settings": {"gi": "direct", "shadow.samples": 8},   fed to rt::Settings (DESIGN.md §12)
//     "animation": [{"target": "<entity name>" | "camera", "loop": true,
//                    "keys": [{"t": 0.0, "position", "rotation_euler_degrees", "scale"}]}]
//   }
//
// - Euler angles rotate about X first, then Y, then Z (fixed axes). Orientation keys default to the
//   entity's current rotation; spot, directional and area lights need one. Lights point along local -Z.
// - Overrides name entities by rt::Name (gltf_loader.h explains glTF names); a name that matches no entity
//   exactly selects every entity named "<name>/..." (all primitives, camera and light of a glTF node).
//   They apply to the base scene and to this file's lights. Missing animation key fields take the
//   entity's transform; keys must be in increasing time; an empty "keys" removes the entity's track.
// - Order: base scene, lights, overrides, camera, animation, settings.
// - Every error names the file, the JSON path of the field (`lights[2].intensity`) and the reason:
//   malformed JSON (with line and column), unknown or duplicate key, wrong type, missing required field,
//   NaN/negative/out-of-range value, unknown light type, cone angles out of order, non-positive size,
//   unknown entity name, errors of the referenced glTF file. Nothing half-built is returned.
#pragma once
#include <string>

#include "runtime/error.h"
#include "runtime/scene/scene.h"

namespace rt {

struct SceneFileInfo {
    // Write the glTF reference as an absolute path instead of relative to the saved file's folder.
    bool absolute_gltf_path = false;
};

// Loads a JSON scene file. The Scene's name is `path`; its `source` records the glTF or built-in base
// (reference as written, resolved path, radiometric, the file) and a snapshot of the base's values.
Result<Scene> load_scene_file(const std::string& path);

// Writes `scene` as a scene file at `path`, atomically (a temporary file renamed over it). It references
// scene.source (kind gltf or builtin; never re-exports the glTF) and writes the camera, every light that
// is not part of the base scene, overrides of base entities whose position, rotation, scale, albedo,
// emission, light, camera or VPL-emitter values differ from the base snapshot (by the base name; a
// renamed entity gets "name", a destroyed one "removed"), the explicit settings and the animation tracks
// that differ from the base. Loading the file gives the same entities and values. Errors (nothing is
// written): no source, non-finite values, entities the format cannot express (a mesh or camera that is not
// in the base scene, a light whose type changed, an unnamed changed entity).
Status save_scene_file(const Scene& scene, const SceneFileInfo& info, const std::string& path);
inline Status save_scene_file(const Scene& scene, const std::string& path) { return save_scene_file(scene, SceneFileInfo{}, path); }

// A built-in scene with its source recorded (kind builtin), so that it can be saved as a scene file. `overrides`
// (the command line's settings) shape the scenes that take settings: arena.lights, arena.light_range, arena.sun_vpls.
Result<Scene> load_builtin_scene(const std::string& name, const Settings& overrides = {});

// `--scene NAME|FILE`: a built-in scene name, a .json scene file or a .gltf/.glb file.
Result<Scene> load_scene(const std::string& name_or_path, const Settings& overrides = {});

}  // namespace rt
