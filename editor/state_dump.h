// A canonical JSON dump of the editable ECS state (every named entity's components with their fields, the
// camera entity, the scene's explicit settings), for tests: the editor writes it (script `dump_state`) and
// the tests make the same dump of a scene loaded from disk, so "reloads to the same ECS state" and "undo
// returns to the original state" are checked field by field. Entities are keyed by name ("#index" when
// unnamed), so a reload that creates them in another order still compares equal.
#pragma once
#include <string>

namespace rt {
struct Scene;
}

namespace editor {

// The dump as JSON text: {"camera": NAME, "entities": {NAME: {COMPONENT: {FIELD: value}}}, "settings": {...}}.
std::string dump_ecs_state(const rt::Scene& scene);

}  // namespace editor
