// Stage viewer extras drawn into the viewport pixels on the CPU:
//   "vpls": the frame's VPLs ("vpls" export) as points over the final image, coloured by their flux;
//   "lgh":  the LGH's grid lights ("lgh" export) as circles of their blending radius r = alpha * h_l over the final
//           image, one colour per level (all levels, or the one EditorState::overlay_level names);
//   on demand, an error heat map of the GPU's final image against the CPU mirror (render::cpu::CpuRenderer) of the
//   same snapshot: per pixel the relMSE term (DESIGN.md §12) mapped through a colour ramp (black 0, blue, green,
//   yellow, red >= 1).
#pragma once
#include <string>

#include "runtime/error.h"

namespace editor {

struct EditorState;

bool is_overlay_stage(const std::string& stage);   // "vpls", "lgh"
// Draws the overlay of st.stage over st.viewport_bgra (which holds the final image); sets st.overlay_points.
void draw_stage_overlay(EditorState& st);
// Renders the last snapshot with the CPU mirror and fills st.error_map / st.error_relmse.
rt::Status compute_error_map(EditorState& st);
// Replaces st.viewport_bgra with the heat map.
void draw_error_map(EditorState& st);

}  // namespace editor
