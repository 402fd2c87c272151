// The editor's Dear ImGui panels, laid out in fixed places around the viewport: entity list, inspector,
// render settings, frame plan (passes run, culled, imported, GPU ms), stage viewer, file. Every edit goes
// through the ECS (patch) or the scene's settings and marks the state dirty.
#pragma once

namespace editor {

struct EditorState;

void draw_panels(EditorState& state, float window_w, float window_h);

}  // namespace editor
