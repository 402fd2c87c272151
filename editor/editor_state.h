// What the editor works on: the scene (an ECS world), the GPU renderer that draws it with the same frame
// graph as `gridlight render`, and the UI state around them (selection, stage shown, last frame's plan).
// Panels edit the registry and the scene's settings; the next frame's extract sees the change, and the
// renderer rebuilds only what the change needs (a moved light regenerates the VPLs and the LGH; α only
// re-splats).
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ecs/entity.h"
#include "editor/edit_history.h"
#include "render/frame_outputs.h"
#include "render/snapshot/extract.h"
#include "runtime/error.h"
#include "runtime/scene/scene.h"
#include "shared/camera.h"

namespace render {
class GpuRenderer;
namespace vk {
class Context;
}
}  // namespace render

namespace editor {

// The stage outputs the stage viewer can show (FrameRequest::exports names; "final" shows "final.ldr").
const std::vector<std::string>& stage_names();

struct EditorState {
    rt::Scene scene;
    std::string scene_arg;                    // as given on the command line
    render::Extractor extractor;
    render::vk::Context* ctx = nullptr;
    std::unique_ptr<render::GpuRenderer> renderer;

    // Viewport rectangle in the window; the frame is rendered at its size.
    int view_x = 300, view_y = 0, view_w = 544, view_h = 408;

    ecs::Entity selected = ecs::null;
    EditHistory history;                      // undo/redo of edits (Ctrl+Z / Ctrl+Y)
    bool edit_pending = false;                // an edit happened this UI frame: committed to the history after it
    std::string edit_label;                   // what it was ("transform.position.x", "drag ceiling-light")
    bool show_help = false;                   // the help panel (F1)
    bool show_markers = true;                 // light markers over the viewport (off: the viewport shows only the frame)

    // The camera of the last rendered frame (projection of light markers, picking, dragging).
    shared::GpuCamera camera{};
    glm::vec3 camera_forward{0.0f, 0.0f, -1.0f};
    float scene_radius = 1.0f;
    bool have_camera = false;
    // Fly controls (camera_control.h): right mouse button held in the viewport looks around.
    float fly_speed = 1.0f;                   // m/s; Shift x4, Alt x0.25
    bool looking = false;
    // Dragging a light with the left mouse button in the camera plane.
    ecs::Entity drag_entity = ecs::null;
    float drag_depth = 0.0f;                  // view depth of the camera plane the light moves in
    glm::vec3 drag_offset{0.0f};              // light position - the mouse's point on that plane at the grab
    // Test hook, set only by the script command `save_hold` (never by the UI): the next save stops after
    // writing its temporary file, writes "<path>.held" with the process id and waits to be killed.
    bool hold_next_save = false;
    std::string stage = "final";
    float stage_exposure = 0.0f;              // stops, for HDR stages
    std::string save_path;
    std::string status;                       // last message shown in the status line
    bool status_error = false;

    // Rendering: a change makes the next loop iteration render; then `progressive_frames` more frames
    // refine it (temporal accumulation, new seeds) while nothing changes.
    bool dirty = true;
    int progressive_frames = 8;
    int progressive_done = 0;
    int extra_frames = 0;                     // frames asked for beyond the refinement (script `frames N`)
    uint64_t frame_index = 0;                 // next frame to render (counts every frame of the session)
    uint64_t sequence_frame = 0;              // frame index within the progressive sequence (0 after an edit):
                                              // the snapshot's frame, so refinement = `gridlight render --frames N`
    uint64_t frames_rendered = 0;
    bool have_frame = false;
    render::FrameOutputs last;                // the last frame's outputs (plan panel)
    std::shared_ptr<const render::FrameSnapshot> last_snapshot;   // its input (CPU mirror heat map)
    // The error heat map against the CPU mirror (viewer_overlay.h), on demand.
    bool show_error_map = false;
    bool error_map_valid = false;
    std::vector<float> error_map;             // per viewport pixel: relative error of the GPU final vs the mirror
    double error_relmse = 0.0;
    size_t overlay_points = 0, overlay_drawn = 0;   // VPLs / grid lights in the overlay, and those on screen
    int overlay_level = 0;                    // the LGH overlay's level (0 = all levels)
    std::vector<std::string> available;       // stages the last frame could export
    std::string shown_stage;                  // the stage the viewport pixels hold
    std::vector<uint8_t> viewport_bgra;       // view_w x view_h
    double last_frame_ms = 0.0;               // wall clock of the last render call

    void set_status(std::string message, bool error = false) {
        status = std::move(message);
        status_error = error;
    }
    // An edit happened: render again and restart the progressive refinement.
    void touch() {
        dirty = true;
        progressive_done = 0;
        sequence_frame = 0;
    }
    // An edit of the scene (registry or settings) through the UI: rendered again and recorded for undo.
    void edit(std::string label) {
        touch();
        edit_pending = true;
        edit_label = std::move(label);
    }
    bool idle() const { return !dirty && progressive_done >= progressive_frames && extra_frames <= 0; }
};

// Renders the next frame if something changed or the progressive refinement is not done; fills
// `state.last` and the viewport pixels. Returns whether a frame was rendered.
rt::Result<bool> render_if_needed(EditorState& state);

// Whether `stage` is in `available`.
bool stage_available(const std::vector<std::string>& available, const std::string& stage);

// Converts the chosen stage (or the final image) to the viewport's BGRA pixels.
void update_viewport_pixels(EditorState& state);

// Saves the scene: the scene-file writer writes "<path>.saving.json" beside `path`, which is then renamed over
// `path` (atomic on POSIX), so a crash mid-save leaves the previous file intact.
rt::Status save_scene(EditorState& state, const std::string& path);

// Replaces the scene with the one at `path` (built-in name, .json or .gltf/.glb): new extractor and renderer,
// history cleared, the first light selected.
rt::Status load_scene_into(EditorState& state, const std::string& path);

// The first light entity of the scene (ecs::null when it has none).
ecs::Entity first_light(const rt::Scene& scene);
// Applies the previous (undo) or next (redo) state of the history; false when there is none.
bool undo_edit(EditorState& state);
bool redo_edit(EditorState& state);

}  // namespace editor
