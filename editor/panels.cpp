#include "editor/panels.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "ecs/components/area_light.h"
#include "ecs/components/camera.h"
#include "ecs/components/directional_light.h"
#include "ecs/components/material.h"
#include "ecs/components/mesh.h"
#include "ecs/components/point_light.h"
#include "ecs/components/spot_light.h"
#include "ecs/components/terrain.h"
#include "ecs/components/transform.h"
#include "ecs/components/vpl_emitter.h"
#include "editor/editor_state.h"
#include "editor/viewer_overlay.h"
#include "editor/viewport_input.h"
#include "editor/widgets.h"
#include "runtime/settings.h"

namespace editor {

namespace {

constexpr float k_left_w = 300.0f;
constexpr ImGuiWindowFlags k_fixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                     ImGuiWindowFlags_NoSavedSettings;

void place(float x, float y, float w, float h) {
    ImGui::SetNextWindowPos(ImVec2(x, y), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(w, h), ImGuiCond_Always);
}

std::string entity_label(const rt::Scene& s, ecs::Entity e) {
    if (const rt::Name* n = s.registry.try_get<rt::Name>(e)) return n->value;
    return rt::str("entity #", ecs::to_index(e));
}

std::vector<const char*> components_of(const ecs::Registry& r, ecs::Entity e) {
    std::vector<const char*> c;
    if (r.all_of<ecs::Transform>(e)) c.push_back("Transform");
    if (r.all_of<ecs::Mesh>(e)) c.push_back("Mesh");
    if (r.all_of<ecs::Material>(e)) c.push_back("Material");
    if (r.all_of<ecs::Camera>(e)) c.push_back("Camera");
    if (r.all_of<ecs::PointLight>(e)) c.push_back("PointLight");
    if (r.all_of<ecs::SpotLight>(e)) c.push_back("SpotLight");
    if (r.all_of<ecs::DirectionalLight>(e)) c.push_back("DirectionalLight");
    if (r.all_of<ecs::AreaLight>(e)) c.push_back("AreaLight");
    if (r.all_of<ecs::VplEmitter>(e)) c.push_back("VplEmitter");
    if (r.all_of<ecs::Terrain>(e)) c.push_back("Terrain");
    return c;
}

void entity_list(EditorState& st) {
    if (!ImGui::BeginChild("entities", ImVec2(0, 0))) {
        ImGui::EndChild();
        return;
    }
    st.scene.registry.each_entity([&](ecs::Entity e) {
        const std::string name = entity_label(st.scene, e);
        if (ui::selectable("entity:" + name, name.c_str(), e == st.selected)) st.selected = e;
        const auto comps = components_of(st.scene.registry, e);
        std::string line;
        for (const char* c : comps) line += (line.empty() ? "" : ", ") + std::string(c);
        ImGui::TextDisabled("  %s", line.c_str());
    });
    ImGui::EndChild();
}

// A light's RGB power shown as a colour (max channel 1) times a scalar with its unit.
template <class Apply>
void colour_and_scalar(const char* what, const char* unit, glm::vec3 value, Apply apply) {
    const float s = std::max({value.x, value.y, value.z});
    glm::vec3 colour = s > 0.0f ? value / s : glm::vec3(1.0f);
    float scalar = s;
    if (ImGui::ColorEdit3(rt::str(what, " colour").c_str(), &colour.x, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_NoInputs))
        apply(colour * scalar);
    if (ui::input_float("light.intensity", rt::str(what, " (", unit, ")").c_str(), scalar) && scalar >= 0.0f &&
        std::isfinite(scalar))
        apply(colour * scalar);
}

constexpr float k_deg = 57.29577951f;

void inspector(EditorState& st) {
    ecs::Registry& r = st.scene.registry;
    const ecs::Entity e = st.selected;
    if (e == ecs::null || !r.valid(e)) {
        ImGui::TextDisabled("Select an entity in the list.");
        return;
    }
    ImGui::Text("%s", entity_label(st.scene, e).c_str());
    ImGui::Separator();
    ImGui::PushItemWidth(110.0f);
    if (const auto* t = r.try_get<ecs::Transform>(e)) {
        ImGui::TextUnformatted("Transform (m)");
        const char* axes[3] = {"x", "y", "z"};
        for (int i = 0; i < 3; ++i) {
            float v = t->position[i];
            if (ui::input_float(rt::str("transform.position.", axes[i]), rt::str("position ", axes[i]).c_str(), v) &&
                std::isfinite(v)) {
                r.patch<ecs::Transform>(e, [&](ecs::Transform& x) { x.position[i] = v; });
                st.edit(rt::str(entity_label(st.scene, e), " position ", axes[i]));
            }
        }
        const glm::vec3 f = t->forward();
        ImGui::TextDisabled("forward %.3f %.3f %.3f", f.x, f.y, f.z);
    }
    auto touch = [&] { st.edit(rt::str("edit ", entity_label(st.scene, e))); };
    if (const auto* l = r.try_get<ecs::PointLight>(e)) {
        ImGui::Separator();
        ImGui::TextUnformatted("Point light");
        colour_and_scalar("intensity", "W/sr", l->intensity, [&](glm::vec3 v) {
            r.patch<ecs::PointLight>(e, [&](ecs::PointLight& x) { x.intensity = v; });
            touch();
        });
        float rad = l->radius;
        if (ui::input_float("light.radius", "radius (m)", rad) && rad >= 0.0f) {
            r.patch<ecs::PointLight>(e, [&](ecs::PointLight& x) { x.radius = rad; });
            touch();
        }
    }
    if (const auto* l = r.try_get<ecs::SpotLight>(e)) {
        ImGui::Separator();
        ImGui::TextUnformatted("Spot light");
        colour_and_scalar("intensity", "W/sr", l->intensity, [&](glm::vec3 v) {
            r.patch<ecs::SpotLight>(e, [&](ecs::SpotLight& x) { x.intensity = v; });
            touch();
        });
        float inner = l->inner_cone * k_deg, outer = l->outer_cone * k_deg;
        if (ui::input_float("light.inner_cone", "inner cone (deg)", inner) && inner >= 0.0f && inner <= outer) {
            r.patch<ecs::SpotLight>(e, [&](ecs::SpotLight& x) { x.inner_cone = inner / k_deg; });
            touch();
        }
        if (ui::input_float("light.outer_cone", "outer cone (deg)", outer) && outer >= inner && outer < 180.0f) {
            r.patch<ecs::SpotLight>(e, [&](ecs::SpotLight& x) { x.outer_cone = outer / k_deg; });
            touch();
        }
    }
    if (const auto* l = r.try_get<ecs::DirectionalLight>(e)) {
        ImGui::Separator();
        ImGui::TextUnformatted("Directional light");
        colour_and_scalar("irradiance", "W/m^2", l->irradiance, [&](glm::vec3 v) {
            r.patch<ecs::DirectionalLight>(e, [&](ecs::DirectionalLight& x) { x.irradiance = v; });
            touch();
        });
    }
    if (const auto* l = r.try_get<ecs::AreaLight>(e)) {
        ImGui::Separator();
        ImGui::TextUnformatted("Area light");
        colour_and_scalar("radiance", "W/(m^2 sr)", l->radiance, [&](glm::vec3 v) {
            r.patch<ecs::AreaLight>(e, [&](ecs::AreaLight& x) { x.radiance = v; });
            touch();
        });
        float w = l->width, h = l->height;
        if (ui::input_float("light.width", "width (m)", w) && w > 0.0f) {
            r.patch<ecs::AreaLight>(e, [&](ecs::AreaLight& x) { x.width = w; });
            touch();
        }
        if (ui::input_float("light.height", "height (m)", h) && h > 0.0f) {
            r.patch<ecs::AreaLight>(e, [&](ecs::AreaLight& x) { x.height = h; });
            touch();
        }
    }
    if (const auto* v = r.try_get<ecs::VplEmitter>(e)) {
        ImGui::Separator();
        ImGui::TextUnformatted("VPL emitter");
        bool enabled = v->enabled;
        if (ui::checkbox("emitter.enabled", "emits VPLs", enabled)) {
            r.patch<ecs::VplEmitter>(e, [&](ecs::VplEmitter& x) { x.enabled = enabled; });
            touch();
        }
        int paths = int(v->path_budget), bounces = int(v->max_bounces);
        if (ui::input_int("emitter.paths", "paths", paths) && paths >= 0) {
            r.patch<ecs::VplEmitter>(e, [&](ecs::VplEmitter& x) { x.path_budget = uint32_t(paths); });
            touch();
        }
        if (ui::input_int("emitter.bounces", "max bounces", bounces) && bounces >= 0 && bounces <= 16) {
            r.patch<ecs::VplEmitter>(e, [&](ecs::VplEmitter& x) { x.max_bounces = uint32_t(bounces); });
            touch();
        }
    }
    if (const auto* m = r.try_get<ecs::Material>(e)) {
        ImGui::Separator();
        ImGui::TextUnformatted("Material");
        glm::vec3 albedo = m->albedo;
        if (ImGui::ColorEdit3("albedo", &albedo.x, ImGuiColorEditFlags_Float)) {
            albedo = glm::clamp(albedo, glm::vec3(0.0f), glm::vec3(1.0f));
            r.patch<ecs::Material>(e, [&](ecs::Material& x) { x.albedo = albedo; });
            touch();
        }
    }
    if (const auto* c = r.try_get<ecs::Camera>(e)) {
        ImGui::Separator();
        ImGui::TextUnformatted("Camera");
        float fov = c->fov_y * k_deg;
        if (ui::input_float("camera.fov", "fov y (deg)", fov) && fov > 1.0f && fov < 179.0f) {
            r.patch<ecs::Camera>(e, [&](ecs::Camera& x) { x.fov_y = fov / k_deg; });
            touch();
        }
    }
    if (const auto* t = r.try_get<ecs::Terrain>(e)) {
        ImGui::Separator();
        ImGui::TextUnformatted("Terrain");
        float cell = t->cell_size, hs = t->height_scale;
        if (ui::input_float("terrain.cell_size", "cell size (m)", cell) && cell > 0.0f) {
            r.patch<ecs::Terrain>(e, [&](ecs::Terrain& x) { x.cell_size = cell; });
            touch();
        }
        if (ui::input_float("terrain.height_scale", "height scale", hs) && hs > 0.0f) {
            r.patch<ecs::Terrain>(e, [&](ecs::Terrain& x) { x.height_scale = hs; });
            touch();
        }
    }
    ImGui::PopItemWidth();
}

// Settings the panel shows, in this order (the table owns types, ranges and defaults).
const char* const k_settings[] = {"gi",           "lgh.alpha",    "lgh.min_level", "lgh.epsilon",
                                  "lgh.shadows",  "shadow.samples", "shadow.min_level", "shadow.jitter",
                                  "interleave",   "temporal",     "direct.shadows", "exposure"};

void apply_setting(EditorState& st, const std::string& key, const std::string& value) {
    rt::Status s = st.scene.settings.set(key, value, "editor");
    if (!s) {
        st.set_status(s.error().message, true);
        return;
    }
    st.set_status(rt::str(key, " = ", value));
    st.edit(rt::str(key, " = ", value));
}

void settings_panel(EditorState& st) {
    ImGui::PushItemWidth(90.0f);
    for (const char* key_c : k_settings) {
        const rt::SettingSpec* spec = rt::find_setting(key_c);
        if (!spec) continue;
        const std::string key(key_c);
        const std::string id = "settings." + key;
        switch (spec->type) {
        case rt::SettingType::boolean: {
            bool v = st.scene.settings.boolean(key);
            if (ui::checkbox(id, key_c, v)) apply_setting(st, key, v ? "on" : "off");
            break;
        }
        case rt::SettingType::integer: {
            int v = int(st.scene.settings.integer(key));
            if (ui::input_int(id, key_c, v)) apply_setting(st, key, rt::str(v));
            break;
        }
        case rt::SettingType::real: {
            float v = float(st.scene.settings.real(key));
            if (ui::input_float(id, key_c, v)) apply_setting(st, key, rt::str(v));
            break;
        }
        case rt::SettingType::choice: {
            ImGui::TextUnformatted(key_c);
            const std::string current = st.scene.settings.choice(key);
            std::string_view rest = spec->choices;
            while (!rest.empty()) {
                const size_t bar = rest.find('|');
                const std::string c(rest.substr(0, bar));
                rest = bar == std::string_view::npos ? std::string_view() : rest.substr(bar + 1);
                if (c == "pathtrace") continue;   // the CPU path tracer is not a GPU frame
                ImGui::SameLine();
                if (ui::radio(id + "." + c, c.c_str(), c == current) && c != current) apply_setting(st, key, c);
            }
            break;
        }
        }
    }
    ImGui::PopItemWidth();
}

void plan_panel(EditorState& st) {
    if (!st.have_frame) {
        ImGui::TextDisabled("no frame yet");
        return;
    }
    const render::FrameOutputs& f = st.last;
    const double total = std::accumulate(f.passes.begin(), f.passes.end(), 0.0,
                                         [](double a, const render::PassTiming& p) { return a + p.gpu_ms; });
    ImGui::Text("frame %llu  %s", static_cast<unsigned long long>(st.frame_index - 1), st.idle() ? "(converged)" : "(refining)");
    ImGui::Text("GPU %.1f ms in %zu passes, wall %.0f ms", total, f.passes.size(), st.last_frame_ms);
    auto rebuilt = f.counters.find("lgh.rebuilt");
    if (rebuilt != f.counters.end()) ImGui::Text("LGH: %s", rebuilt->second > 0 ? "rebuilt" : "imported (not rebuilt)");
    if (ImGui::BeginTable("passes", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY | ImGuiTableFlags_BordersInnerV,
                          ImVec2(0, 170))) {
        ImGui::TableSetupColumn("pass");
        ImGui::TableSetupColumn("GPU ms", ImGuiTableColumnFlags_WidthFixed, 60.0f);
        ImGui::TableHeadersRow();
        for (const auto& p : f.passes) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(p.name.c_str());
            ImGui::TableNextColumn();
            ImGui::Text("%.2f", p.gpu_ms);
        }
        ImGui::EndTable();
    }
    auto list = [](const char* what, const std::vector<std::string>& v) {
        std::string s;
        for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
        ImGui::TextWrapped("%s: %s", what, s.empty() ? "-" : s.c_str());
    };
    list("culled", f.culled);
    list("imported", f.imported);
    for (const char* k : {"vpl.count", "lgh.levels", "lgh.lights"}) {
        auto it = f.counters.find(k);
        if (it != f.counters.end()) ImGui::Text("%s %.0f", k, it->second);
    }
}

void stage_panel(EditorState& st) {
    int column = 0;
    for (const std::string& s : stage_names()) {
        const bool ok = std::find(st.available.begin(), st.available.end(), s) != st.available.end();
        if (column % 2) ImGui::SameLine(150.0f);
        ImGui::BeginDisabled(!ok);
        if (ui::radio("stage." + s, s.c_str(), st.stage == s) && ok && st.stage != s) {
            st.stage = s;
            st.touch();   // the next frame exports it
        }
        ImGui::EndDisabled();
        ++column;
    }
    ImGui::PushItemWidth(90.0f);
    if (ui::input_float("stage.exposure", "exposure (stops)", st.stage_exposure) && std::isfinite(st.stage_exposure))
        update_viewport_pixels(st);
    ImGui::PopItemWidth();
    ui::checkbox("stage.markers", "light markers", st.show_markers);
    ImGui::SameLine();
    if (ui::checkbox("stage.error_map", "error vs CPU mirror", st.show_error_map)) {
        if (st.show_error_map) {
            rt::Status s = compute_error_map(st);
            if (s) st.set_status(rt::str("error vs CPU mirror: relMSE ", st.error_relmse));
            else {
                st.show_error_map = false;
                st.set_status(s.error().message, true);
            }
        }
        update_viewport_pixels(st);
    }
    if (st.show_error_map && !st.error_map_valid && st.idle()) {   // refreshed once the frame has converged
        rt::Status s = compute_error_map(st);
        if (s) st.set_status(rt::str("error vs CPU mirror: relMSE ", st.error_relmse));
        update_viewport_pixels(st);
    }
    ImGui::TextDisabled("showing %s", st.shown_stage.c_str());
    if (st.stage == "lgh") {
        int level = st.overlay_level;
        ImGui::PushItemWidth(40.0f);
        if (ui::input_int("stage.level", "level", level) && level >= 0 && level <= 16) {
            st.overlay_level = level;
            update_viewport_pixels(st);
        }
        ImGui::PopItemWidth();
        ImGui::SameLine();
        ImGui::TextDisabled("(0 = all) %zu lights, %zu drawn", st.overlay_points, st.overlay_drawn);
    } else if (st.stage == "vpls") {
        ImGui::TextDisabled("%zu VPLs, %zu on screen", st.overlay_points, st.overlay_drawn);
    }
}

void help_panel(EditorState& st, float window_w, float window_h) {
    const float w = 420.0f, h = 250.0f;
    ImGui::SetNextWindowPos(ImVec2((window_w - w) * 0.5f, (window_h - h) * 0.5f), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(w, h), ImGuiCond_Always);
    bool open = true;
    if (ImGui::Begin("Help: keyboard and mouse", &open, k_fixed)) {
        if (ImGui::BeginTable("shortcuts", 2, ImGuiTableFlags_RowBg)) {
            ImGui::TableSetupColumn("key", ImGuiTableColumnFlags_WidthFixed, 160.0f);
            ImGui::TableSetupColumn("action");
            for (const auto& [key, what] : shortcut_list()) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(key.c_str());
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(what.c_str());
            }
            ImGui::EndTable();
        }
        widgets().record("help.shortcuts");
        if (ui::button("help.close", "Close")) open = false;
    }
    ImGui::End();
    if (!open) st.show_help = false;
}

void file_panel(EditorState& st) {
    ImGui::TextWrapped("scene: %s", st.scene.name.c_str());
    ImGui::PushItemWidth(-1.0f);
    ui::input_text("file.path", "##path", st.save_path);
    ImGui::PopItemWidth();
    if (ui::button("file.save", "Save")) {
        rt::Status s = save_scene(st, st.save_path);
        if (s) st.set_status(rt::str("saved ", st.save_path));
        else st.set_status(s.error().message, true);
    }
    ImGui::SameLine();
    if (ui::button("file.load", "Load")) {
        const std::string path = st.save_path;
        rt::Status s = load_scene_into(st, path);
        if (s) st.set_status(rt::str("loaded ", path));
        else st.set_status(s.error().message, true);
    }
    ImGui::SameLine();
    if (ui::button("file.help", "Help (F1)")) st.show_help = !st.show_help;
    ImGui::TextDisabled("undo %zu, redo %zu", st.history.undo_count(), st.history.redo_count());
    // Editor options (not saved with the scene).
    int pf = st.progressive_frames;
    ImGui::PushItemWidth(70.0f);
    if (ui::input_int("editor.progressive", "refine frames", pf) && pf >= 0 && pf <= 1000) st.progressive_frames = pf;
    float speed = st.fly_speed;
    if (ui::input_float("editor.fly_speed", "fly speed (m/s)", speed) && speed > 0.0f && std::isfinite(speed))
        st.fly_speed = speed;
    ImGui::PopItemWidth();
    if (!st.status.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, st.status_error ? ImVec4(1.0f, 0.45f, 0.4f, 1.0f) : ImVec4(0.7f, 0.9f, 0.7f, 1.0f));
        ImGui::TextWrapped("%s", st.status.c_str());
        ImGui::PopStyleColor();
    }
}

}  // namespace

void draw_panels(EditorState& st, float window_w, float window_h) {
    handle_shortcuts(st);
    viewport_input(st);
    draw_light_markers(st);
    // The panels are laid out around at least the default viewport (544x408); a smaller frame (--viewport) sits in
    // its top-left corner.
    const float vx = float(st.view_x), vw = float(std::max(st.view_w, 544)), vh = float(std::max(st.view_h, 408));
    const float right_x = vx + vw, right_w = window_w - right_x;
    const float bottom_y = vh, bottom_h = window_h - vh;

    place(0, 0, k_left_w, 250);
    if (ImGui::Begin("Entities", nullptr, k_fixed)) entity_list(st);
    ImGui::End();
    place(0, 250, k_left_w, window_h - 250);
    if (ImGui::Begin("Inspector", nullptr, k_fixed)) inspector(st);
    ImGui::End();
    place(right_x, 0, right_w, 300);
    if (ImGui::Begin("Render settings", nullptr, k_fixed)) settings_panel(st);
    ImGui::End();
    place(right_x, 300, right_w, window_h - 300);
    if (ImGui::Begin("Frame plan", nullptr, k_fixed)) plan_panel(st);
    ImGui::End();
    place(vx, bottom_y, vw * 0.55f, bottom_h);
    if (ImGui::Begin("Stage viewer", nullptr, k_fixed)) stage_panel(st);
    ImGui::End();
    place(vx + vw * 0.55f, bottom_y, vw * 0.45f, bottom_h);
    if (ImGui::Begin("File", nullptr, k_fixed)) file_panel(st);
    ImGui::End();
    if (st.show_help) help_panel(st, window_w, window_h);
    // An edit made this frame becomes one undo step once no widget is held (a colour drag, a light drag).
    if (st.edit_pending && st.drag_entity == ecs::null && !ImGui::IsAnyItemActive()) {
        st.history.commit(st.scene, st.edit_label);
        st.edit_pending = false;
    }
}

}  // namespace editor
