#include "editor/editor_state.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "render/gpu_renderer.h"
#include "runtime/scene/scene_file.h"
#include "shared/color.h"

namespace editor {

const std::vector<std::string>& stage_names() {
    static const std::vector<std::string> names = {
        "final",          "gbuffer.normal", "gbuffer.albedo", "gbuffer.depth",       "direct",
        "indirect",       "indirect.unshadowed", "shadow.s",  "shadow.u",            "terrain.gi"};
    return names;
}

namespace {

// The stages this frame's graph has (the renderer refuses to export one it does not have).
std::vector<std::string> stages_of(const render::FrameSnapshot& snap) {
    std::vector<std::string> s = {"final", "gbuffer.normal", "gbuffer.albedo", "gbuffer.depth"};
    if (!snap.lights.empty()) s.push_back("direct");
    const std::string gi = snap.gi();
    if ((gi == "ir" || gi == "lgh") && !snap.emitters.empty()) {
        s.push_back("indirect");
        if (gi == "lgh") {
            s.push_back("indirect.unshadowed");
            if (snap.settings.boolean("lgh.shadows")) {
                s.push_back("shadow.s");
                s.push_back("shadow.u");
            }
        }
    }
    if (!snap.terrains.empty() && snap.settings.boolean("terrain.gi")) s.push_back("terrain.gi");
    return s;
}

uint8_t to_byte(float v) { return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

}  // namespace

rt::Result<bool> render_if_needed(EditorState& st) {
    if (st.idle()) return false;
    render::ExtractRequest req;
    req.width = st.view_w;
    req.height = st.view_h;
    req.frame = st.frame_index;
    req.time = 0.0;   // the editor holds the animation still: edits are what changes
    GL_TRY_ASSIGN(render::FrameSnapshot snap, st.extractor.extract(st.scene, req));
    st.available = stages_of(snap);
    if (std::find(st.available.begin(), st.available.end(), st.stage) == st.available.end()) st.stage = "final";
    render::FrameRequest fr;
    fr.exports.push_back("final.ldr");
    if (st.stage != "final") fr.exports.push_back(st.stage);
    const auto t0 = std::chrono::steady_clock::now();
    GL_TRY_ASSIGN(st.last, st.renderer->render(snap, fr));
    st.last_frame_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    st.have_frame = true;
    st.frame_index++;
    st.frames_rendered++;
    if (st.dirty) {
        st.dirty = false;
        st.progressive_done = 0;
    } else if (st.progressive_done < st.progressive_frames) {
        st.progressive_done++;
    } else {
        st.extra_frames--;
    }
    update_viewport_pixels(st);
    return true;
}

void update_viewport_pixels(EditorState& st) {
    if (!st.have_frame) return;
    const rt::Image* im = nullptr;
    std::string shown = st.stage;
    if (st.stage == "final") {
        auto it = st.last.images.find("final.ldr");
        if (it != st.last.images.end()) im = &it->second;
    } else {
        auto it = st.last.images.find(st.stage);
        if (it != st.last.images.end()) im = &it->second;
    }
    if (!im) {   // the stage was chosen after the frame: show the final image until the next one
        auto it = st.last.images.find("final.ldr");
        if (it == st.last.images.end()) return;
        im = &it->second;
        shown = "final";
    }
    st.shown_stage = shown;
    const int w = st.view_w, h = st.view_h;
    st.viewport_bgra.assign(size_t(w) * h * 4, 0);
    const float scale = std::exp2(st.stage_exposure);
    float dmin = 1e30f, dmax = -1e30f;
    if (shown == "gbuffer.depth") {
        for (size_t i = 0; i < im->pixel_count(); ++i) {
            const float d = im->rgba[i * 4];
            if (d > 0.0f && d < 1.0f) {
                dmin = std::min(dmin, d);
                dmax = std::max(dmax, d);
            }
        }
    }
    for (int y = 0; y < std::min(h, im->height); ++y) {
        for (int x = 0; x < std::min(w, im->width); ++x) {
            const float* p = im->pixel(x, y);
            glm::vec3 c(p[0], p[1], p[2]);
            if (shown == "final") {
                // already display-encoded
            } else if (shown == "gbuffer.normal") {
                c = c * 0.5f + glm::vec3(0.5f);
            } else if (shown == "gbuffer.albedo") {
                c = glm::vec3(shared::linear_to_srgb(c.x), shared::linear_to_srgb(c.y), shared::linear_to_srgb(c.z));
            } else if (shown == "gbuffer.depth") {
                const float d = p[0];
                const float v = (d <= 0.0f || d >= 1.0f || dmax <= dmin) ? 0.0f : 1.0f - (d - dmin) / (dmax - dmin);
                c = glm::vec3(v);
            } else {
                if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z)) c = glm::vec3(1.0f, 0.0f, 1.0f);
                else c = shared::display_encode(c * scale);
            }
            uint8_t* o = &st.viewport_bgra[(size_t(y) * w + x) * 4];
            o[0] = to_byte(c.z);
            o[1] = to_byte(c.y);
            o[2] = to_byte(c.x);
            o[3] = 255;
        }
    }
}

rt::Status save_scene(EditorState& st, const std::string& path) {
    if (path.empty()) return rt::Error{"save: no file name given"};
    GL_TRY(rt::save_scene_file(st.scene, path));
    return {};
}

}  // namespace editor
