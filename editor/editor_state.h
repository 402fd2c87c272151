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
#include "render/frame_outputs.h"
#include "render/snapshot/extract.h"
#include "runtime/error.h"
#include "runtime/scene/scene.h"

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
    uint64_t frame_index = 0;                 // next frame to render
    uint64_t frames_rendered = 0;
    bool have_frame = false;
    render::FrameOutputs last;                // the last frame's outputs (plan panel)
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
    }
    bool idle() const { return !dirty && progressive_done >= progressive_frames && extra_frames <= 0; }
};

// Renders the next frame if something changed or the progressive refinement is not done; fills
// `state.last` and the viewport pixels. Returns whether a frame was rendered.
rt::Result<bool> render_if_needed(EditorState& state);

// Converts the chosen stage (or the final image) to the viewport's BGRA pixels.
void update_viewport_pixels(EditorState& state);

// Saves the scene through the scene-file writer (a temporary file renamed over `path`).
rt::Status save_scene(EditorState& state, const std::string& path);

}  // namespace editor
