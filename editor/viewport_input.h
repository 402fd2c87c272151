// What the mouse and keyboard do in the viewport (the rectangle the frame is shown in), read from Dear ImGui's
// IO so that injected script input and a user's input take the same path:
//   - fly camera: right mouse button held in the viewport looks around (yaw/pitch), W/S forward/back, A/D left/
//     right, E/Q up/down at EditorState::fly_speed m/s (Shift x4, Alt x0.25). Navigation, not an edit: it is not
//     in the undo history and it triggers no VPL or LGH rebuild;
//   - lights: a marker at each light's projected position (recorded as widget "light:NAME"); a left click within
//     k_pick_radius pixels of one selects it and dragging moves it in the camera plane through it (one undo step);
//   - shortcuts (not while a text field has focus): Ctrl+Z undo, Ctrl+Y / Ctrl+Shift+Z redo, Ctrl+S save, F1 help.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

namespace editor {

struct EditorState;

inline constexpr float k_pick_radius = 14.0f;   // pixels

// The shortcuts, as the help panel lists them (key, action).
const std::vector<std::pair<std::string, std::string>>& shortcut_list();

// Called once per UI frame between ImGui::NewFrame and the panels.
void viewport_input(EditorState& st);
void handle_shortcuts(EditorState& st);
// Draws the light markers over the viewport (background draw list, under the panels) and records them.
void draw_light_markers(EditorState& st);

}  // namespace editor
