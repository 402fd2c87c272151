#include "editor/edit_history.h"

#include "ecs/components/same.h"
#include "runtime/scene/scene.h"

namespace editor {

namespace {

using ecs::same;

template <class T>
void take(const ecs::Registry& r, ecs::Entity e, std::optional<T>& out) {
    if (const T* c = r.try_get<T>(e)) out = *c;
}

// Writes `want` into `e`'s component when it exists on both sides and differs (the editor never adds or
// removes components, so presence is not restored).
template <class T>
bool put(ecs::Registry& r, ecs::Entity e, const std::optional<T>& want) {
    if (!want) return false;
    const T* have = r.try_get<T>(e);
    if (!have || same(*have, *want)) return false;
    r.replace<T>(e, *want);
    return true;
}

}  // namespace

EditableState capture_editable(const rt::Scene& scene) {
    EditableState s;
    const ecs::Registry& r = scene.registry;
    r.each_entity([&](ecs::Entity e) {
        EntityEdits x;
        x.entity = e;
        if (e != scene.camera) take(r, e, x.transform);   // navigation is not an edit
        take(r, e, x.point);
        take(r, e, x.spot);
        take(r, e, x.directional);
        take(r, e, x.area);
        take(r, e, x.emitter);
        take(r, e, x.material);
        take(r, e, x.camera);
        take(r, e, x.terrain);
        s.entities.push_back(std::move(x));
    });
    s.settings = scene.settings;
    return s;
}

bool restore_editable(rt::Scene& scene, const EditableState& s) {
    ecs::Registry& r = scene.registry;
    bool changed = false;
    for (const EntityEdits& x : s.entities) {
        if (!r.valid(x.entity)) continue;
        changed |= put(r, x.entity, x.transform);
        changed |= put(r, x.entity, x.point);
        changed |= put(r, x.entity, x.spot);
        changed |= put(r, x.entity, x.directional);
        changed |= put(r, x.entity, x.area);
        changed |= put(r, x.entity, x.emitter);
        changed |= put(r, x.entity, x.material);
        changed |= put(r, x.entity, x.camera);
        changed |= put(r, x.entity, x.terrain);
    }
    if (scene.settings.explicit_values() != s.settings.explicit_values()) {
        scene.settings = s.settings;
        changed = true;
    }
    return changed;
}

void EditHistory::reset(const rt::Scene& scene) {
    current_ = capture_editable(scene);
    undo_.clear();
    redo_.clear();
}

void EditHistory::commit(const rt::Scene& scene, const std::string& label) {
    EditableState next = capture_editable(scene);
    next.label = label;
    undo_.push_back(std::move(current_));
    if (undo_.size() > k_max_depth) undo_.erase(undo_.begin());
    current_ = std::move(next);
    redo_.clear();
}

bool EditHistory::undo(rt::Scene& scene, std::string& label) {
    if (undo_.empty()) return false;
    label = current_.label;
    redo_.push_back(std::move(current_));
    current_ = std::move(undo_.back());
    undo_.pop_back();
    restore_editable(scene, current_);
    return true;
}

bool EditHistory::redo(rt::Scene& scene, std::string& label) {
    if (redo_.empty()) return false;
    undo_.push_back(std::move(current_));
    current_ = std::move(redo_.back());
    redo_.pop_back();
    label = current_.label;
    restore_editable(scene, current_);
    return true;
}

}  // namespace editor
