#include "editor/editor_state.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "ecs/components/area_light.h"
#include "ecs/components/directional_light.h"
#include "ecs/components/point_light.h"
#include "ecs/components/spot_light.h"
#include "editor/viewer_overlay.h"
#include "render/gpu_renderer.h"
#include "render/vk/context.h"
#include "runtime/log.h"
#include "runtime/scene/scene_file.h"
#include "shared/color.h"

namespace editor {

const std::vector<std::string>& stage_names() {
    static const std::vector<std::string> names = {
        "final",          "gbuffer.normal", "gbuffer.albedo", "gbuffer.depth",       "direct",
        "indirect",       "indirect.unshadowed", "shadow.s",  "shadow.u",            "terrain.gi",
        "vpls",           "lgh"};
    return names;
}

namespace {

// The stages this frame's graph has (the renderer refuses to export one it does not have).
std::vector<std::string> stages_of(const render::FrameSnapshot& snap) {
    std::vector<std::string> s = {"final", "gbuffer.normal", "gbuffer.albedo", "gbuffer.depth"};
    const std::string gi0 = snap.gi();
    if ((gi0 == "ir" || gi0 == "lgh") && !snap.emitters.empty()) s.push_back("vpls");
    if (gi0 == "lgh" && !snap.emitters.empty()) s.push_back("lgh");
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
    req.frame = st.sequence_frame;
    req.time = 0.0;   // the editor holds the animation still: edits are what changes
    GL_TRY_ASSIGN(render::FrameSnapshot snap, st.extractor.extract(st.scene, req));
    st.available = stages_of(snap);
    if (!stage_available(st.available, st.stage)) st.stage = "final";
    render::FrameRequest fr;
    fr.exports.push_back("final.ldr");
    if (is_overlay_stage(st.stage)) {
        if (stage_available(st.available, st.stage)) fr.exports.push_back(st.stage);
    } else if (st.stage != "final") {
        fr.exports.push_back(st.stage);
    }
    const auto t0 = std::chrono::steady_clock::now();
    GL_TRY_ASSIGN(st.last, st.renderer->render(snap, fr));
    st.last_frame_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    st.have_frame = true;
    st.camera = snap.camera;
    st.camera_forward = snap.camera_forward;
    st.scene_radius = snap.scene_radius;
    st.have_camera = true;
    st.last_snapshot = std::make_shared<render::FrameSnapshot>(std::move(snap));
    st.error_map_valid = false;   // a new frame: the heat map of the old one is stale
    st.frame_index++;
    st.sequence_frame++;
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
    std::string shown = is_overlay_stage(st.stage) ? std::string("final") : st.stage;
    if (shown == "final") {
        auto it = st.last.images.find("final.ldr");
        if (it != st.last.images.end()) im = &it->second;
    } else {
        auto it = st.last.images.find(shown);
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
    if (is_overlay_stage(st.stage)) {
        draw_stage_overlay(st);
        st.shown_stage = st.stage + " over final";
    }
    if (st.show_error_map && st.error_map_valid) draw_error_map(st);
}

bool stage_available(const std::vector<std::string>& available, const std::string& stage) {
    return std::find(available.begin(), available.end(), stage) != available.end();
}

ecs::Entity first_light(const rt::Scene& s) {
    ecs::Entity found = ecs::null;
    s.registry.each_entity([&](ecs::Entity e) {
        if (found != ecs::null) return;
        const auto& r = s.registry;
        if (r.all_of<ecs::PointLight>(e) || r.all_of<ecs::SpotLight>(e) || r.all_of<ecs::AreaLight>(e) ||
            r.all_of<ecs::DirectionalLight>(e))
            found = e;
    });
    return found;
}

namespace {

// The test hook of `save_hold` (EditorState::hold_next_save): the temporary file is complete, the rename has not
// happened. Announces the state in "<path>.held" (written through its own temporary name, so a reader never
// sees half of it) and waits for the test's SIGKILL; gives up after two minutes without completing the save.
[[noreturn]] void hold_in_save(const std::string& path, const std::string& temp) {
    const std::string marker = path + ".held", marker_temp = marker + ".tmp";
    {
        std::ofstream m(marker_temp);
        m << getpid() << "\n" << temp << "\n";
    }
    std::error_code ec;
    std::filesystem::rename(marker_temp, marker, ec);
    rt::log_info("editor: save held after writing ", temp, " (pid ", getpid(), "), waiting to be killed");
    for (int i = 0; i < 1200; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    std::fprintf(stderr, "gridlight-editor: save_hold: nobody killed the editor within 120 s\n");
    std::_Exit(3);
}

}  // namespace

rt::Status save_scene(EditorState& st, const std::string& path) {
    if (path.empty()) return rt::Error{"save: no file name given"};
    // Beside the target (same folder: the rename is atomic, and a referenced glTF's relative path stays right).
    const std::string temp = path + ".saving.json";
    GL_TRY(rt::save_scene_file(st.scene, temp));
    if (st.hold_next_save) {
        st.hold_next_save = false;
        hold_in_save(path, temp);
    }
    std::error_code ec;
    std::filesystem::rename(temp, path, ec);
    if (ec) {
        std::filesystem::remove(temp, ec);
        return rt::Error{rt::str("save: cannot rename the temporary file over ", path, ": ", ec.message())};
    }
    return {};
}

rt::Status load_scene_into(EditorState& st, const std::string& path) {
    if (path.empty()) return rt::Error{"load: no file name given"};
    GL_TRY_ASSIGN(rt::Scene scene, rt::load_scene(path));
    // A fresh renderer: its caches (geometry, BVH, VPLs, LGH, history) belong to the old scene.
    GL_TRY_ASSIGN(std::unique_ptr<render::GpuRenderer> renderer, render::GpuRenderer::create(*st.ctx));
    st.renderer = std::move(renderer);
    st.scene = std::move(scene);
    st.extractor = render::Extractor();
    st.scene_arg = path;
    st.selected = first_light(st.scene);
    st.drag_entity = ecs::null;
    st.looking = false;
    st.history.reset(st.scene);
    st.edit_pending = false;
    st.have_frame = false;
    st.last_snapshot.reset();
    st.touch();
    return {};
}

bool undo_edit(EditorState& st) {
    std::string label;
    if (!st.history.undo(st.scene, label)) {
        st.set_status("nothing to undo");
        return false;
    }
    st.touch();
    st.set_status(rt::str("undid ", label));
    return true;
}

bool redo_edit(EditorState& st) {
    std::string label;
    if (!st.history.redo(st.scene, label)) {
        st.set_status("nothing to redo");
        return false;
    }
    st.touch();
    st.set_status(rt::str("redid ", label));
    return true;
}

}  // namespace editor
