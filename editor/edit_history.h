// Undo/redo of the editor's edits. The history keeps whole copies of the editable state (every entity's
// components and the scene's settings) at each committed edit; scenes an editor edits by hand are small, and a
// copy makes undo exact (no inverse operation to get wrong). Restoring patches only the components that differ,
// so an undo triggers exactly the rebuilds the edit it reverts did (an undone alpha change does not regenerate
// the VPLs). The camera's transform is left out: flying is navigation, not an edit.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "ecs/components/area_light.h"
#include "ecs/components/camera.h"
#include "ecs/components/directional_light.h"
#include "ecs/components/material.h"
#include "ecs/components/point_light.h"
#include "ecs/components/spot_light.h"
#include "ecs/components/terrain.h"
#include "ecs/components/transform.h"
#include "ecs/components/vpl_emitter.h"
#include "runtime/settings.h"

namespace rt {
struct Scene;
}

namespace editor {

struct EntityEdits {
    ecs::Entity entity = ecs::null;
    std::optional<ecs::Transform> transform;
    std::optional<ecs::PointLight> point;
    std::optional<ecs::SpotLight> spot;
    std::optional<ecs::DirectionalLight> directional;
    std::optional<ecs::AreaLight> area;
    std::optional<ecs::VplEmitter> emitter;
    std::optional<ecs::Material> material;
    std::optional<ecs::Camera> camera;
    std::optional<ecs::Terrain> terrain;
};

struct EditableState {
    std::vector<EntityEdits> entities;
    rt::Settings settings;
    std::string label;   // the edit that led to this state
};

EditableState capture_editable(const rt::Scene& scene);
// Writes `state` back; returns whether anything differed.
bool restore_editable(rt::Scene& scene, const EditableState& state);

class EditHistory {
public:
    // Forgets everything; `scene` is the state the first undo returns to.
    void reset(const rt::Scene& scene);
    // The scene was edited (`label`): the previous state goes on the undo stack, the redo stack is cleared.
    void commit(const rt::Scene& scene, const std::string& label);
    // Undo: back to the state before the last commit; the label of the edit undone in `label`.
    bool undo(rt::Scene& scene, std::string& label);
    bool redo(rt::Scene& scene, std::string& label);
    size_t undo_count() const { return undo_.size(); }
    size_t redo_count() const { return redo_.size(); }

private:
    EditableState current_;
    std::vector<EditableState> undo_, redo_;
    static constexpr size_t k_max_depth = 256;
};

}  // namespace editor
