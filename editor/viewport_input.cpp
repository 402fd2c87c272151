#include "editor/viewport_input.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "ecs/components/area_light.h"
#include "ecs/components/point_light.h"
#include "ecs/components/spot_light.h"
#include "ecs/components/transform.h"
#include "editor/editor_state.h"
#include "editor/widgets.h"
#include <glm/gtc/quaternion.hpp>

namespace editor {

namespace {

constexpr float k_look_radians_per_pixel = 0.004f;
constexpr float k_max_pitch = 1.55f;   // just under 90 degrees

bool in_viewport(const EditorState& st, const ImVec2& m) {
    return m.x >= float(st.view_x) && m.y >= float(st.view_y) && m.x < float(st.view_x + st.view_w) &&
           m.y < float(st.view_y + st.view_h);
}

// Lights with a position (directional lights have none to drag).
bool has_position(const ecs::Registry& r, ecs::Entity e) {
    return r.all_of<ecs::Transform>(e) &&
           (r.all_of<ecs::PointLight>(e) || r.all_of<ecs::SpotLight>(e) || r.all_of<ecs::AreaLight>(e));
}

std::string name_of(const rt::Scene& s, ecs::Entity e) {
    if (const rt::Name* n = s.registry.try_get<rt::Name>(e)) return n->value;
    return rt::str("#", ecs::to_index(e));
}

// Window pixel of world point `p` (false when behind the camera).
bool to_window(const EditorState& st, const glm::vec3& p, ImVec2& out, float* depth = nullptr) {
    const glm::vec4 c = st.camera.view_proj * glm::vec4(p, 1.0f);
    if (c.w <= 1e-6f) return false;
    out.x = float(st.view_x) + (c.x / c.w * 0.5f + 0.5f) * float(st.view_w);
    out.y = float(st.view_y) + (c.y / c.w * 0.5f + 0.5f) * float(st.view_h);
    if (depth) *depth = glm::dot(p - st.camera.position, st.camera_forward);
    return true;
}

// The world point under window pixel `m` at view depth `depth` (along the camera's forward axis).
glm::vec3 on_camera_plane(const EditorState& st, const ImVec2& m, float depth) {
    const glm::vec2 pixel(m.x - float(st.view_x), m.y - float(st.view_y));
    const glm::vec3 dir = shared::camera_ray_direction(st.camera, pixel);
    const float along = glm::dot(dir, st.camera_forward);
    return st.camera.position + dir * (depth / std::max(along, 1e-6f));
}

void fly(EditorState& st, const ImGuiIO& io) {
    ecs::Registry& r = st.scene.registry;
    const ecs::Entity cam = st.scene.camera;
    if (cam == ecs::null || !r.valid(cam) || !r.all_of<ecs::Transform>(cam)) return;
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Right) && in_viewport(st, io.MousePos) && !io.WantCaptureMouse) st.looking = true;
    if (!io.MouseDown[ImGuiMouseButton_Right]) st.looking = false;

    const ecs::Transform& t = r.get<ecs::Transform>(cam);
    glm::vec3 f = t.forward();
    float yaw = std::atan2(-f.x, -f.z), pitch = std::asin(std::clamp(f.y, -1.0f, 1.0f));
    bool turned = false;
    if (st.looking && (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)) {
        yaw -= io.MouseDelta.x * k_look_radians_per_pixel;
        pitch = std::clamp(pitch - io.MouseDelta.y * k_look_radians_per_pixel, -k_max_pitch, k_max_pitch);
        turned = true;
    }
    glm::vec3 move(0.0f);   // x right, y up, z forward
    if (!io.WantTextInput && !io.KeyCtrl) {
        if (io.KeysDown[GLFW_KEY_W]) move.z += 1.0f;
        if (io.KeysDown[GLFW_KEY_S]) move.z -= 1.0f;
        if (io.KeysDown[GLFW_KEY_D]) move.x += 1.0f;
        if (io.KeysDown[GLFW_KEY_A]) move.x -= 1.0f;
        if (io.KeysDown[GLFW_KEY_E]) move.y += 1.0f;
        if (io.KeysDown[GLFW_KEY_Q]) move.y -= 1.0f;
    }
    const bool moving = move != glm::vec3(0.0f);
    if (!turned && !moving) return;
    const glm::quat rot = turned ? glm::angleAxis(yaw, glm::vec3(0, 1, 0)) * glm::angleAxis(pitch, glm::vec3(1, 0, 0))
                                 : t.rotation;
    glm::vec3 pos = t.position;
    if (moving) {
        const float speed = st.fly_speed * (io.KeyShift ? 4.0f : 1.0f) * (io.KeyAlt ? 0.25f : 1.0f);
        const glm::vec3 fwd = rot * glm::vec3(0, 0, -1), right = rot * glm::vec3(1, 0, 0);
        pos += (fwd * move.z + right * move.x + glm::vec3(0, 1, 0) * move.y) * (speed * io.DeltaTime);
    }
    r.patch<ecs::Transform>(cam, [&](ecs::Transform& x) {
        x.position = pos;
        x.rotation = rot;
    });
    st.touch();   // navigation: re-rendered, not recorded in the history
}

void pick_and_drag(EditorState& st, const ImGuiIO& io) {
    ecs::Registry& r = st.scene.registry;
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && in_viewport(st, io.MousePos) && !io.WantCaptureMouse &&
        st.have_camera) {
        ecs::Entity best = ecs::null;
        float best_d = k_pick_radius, best_depth = 0.0f;
        r.each_entity([&](ecs::Entity e) {
            if (!has_position(r, e)) return;
            ImVec2 p;
            float depth = 0.0f;
            if (!to_window(st, r.get<ecs::Transform>(e).position, p, &depth) || depth <= 0.0f) return;
            const float d = std::hypot(p.x - io.MousePos.x, p.y - io.MousePos.y);
            if (d <= best_d) {
                best_d = d;
                best = e;
                best_depth = depth;
            }
        });
        if (best != ecs::null) {
            st.selected = best;
            st.drag_entity = best;
            st.drag_depth = best_depth;
            st.drag_offset = r.get<ecs::Transform>(best).position - on_camera_plane(st, io.MousePos, best_depth);
        }
    }
    if (st.drag_entity == ecs::null) return;
    if (!r.valid(st.drag_entity) || !io.MouseDown[ImGuiMouseButton_Left]) {
        st.drag_entity = ecs::null;
        return;
    }
    if (io.MouseDelta.x == 0.0f && io.MouseDelta.y == 0.0f) return;
    const glm::vec3 p = on_camera_plane(st, io.MousePos, st.drag_depth) + st.drag_offset;
    r.patch<ecs::Transform>(st.drag_entity, [&](ecs::Transform& x) { x.position = p; });
    st.edit(rt::str("drag ", name_of(st.scene, st.drag_entity)));
}

}  // namespace

const std::vector<std::pair<std::string, std::string>>& shortcut_list() {
    static const std::vector<std::pair<std::string, std::string>> list = {
        {"Ctrl+Z", "undo the last edit"},
        {"Ctrl+Y, Ctrl+Shift+Z", "redo"},
        {"Ctrl+S", "save to the file field's path"},
        {"F1", "show / hide this help"},
        {"right mouse (hold)", "look around (in the viewport)"},
        {"W / S, A / D, E / Q", "fly forward / back, left / right, up / down"},
        {"Shift / Alt", "fly 4x faster / 4x slower"},
        {"left mouse on a light", "select it; drag to move it in the camera plane"},
        {"Enter", "commit a typed value"},
    };
    return list;
}

void viewport_input(EditorState& st) {
    const ImGuiIO& io = ImGui::GetIO();
    fly(st, io);
    pick_and_drag(st, io);
}

void handle_shortcuts(EditorState& st) {
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantTextInput) return;   // a text field has its own Ctrl+Z
    if (ImGui::IsKeyPressed(GLFW_KEY_F1, false)) st.show_help = !st.show_help;
    if (!io.KeyCtrl) return;
    if (ImGui::IsKeyPressed(GLFW_KEY_Z, false)) {
        if (io.KeyShift) redo_edit(st);
        else undo_edit(st);
    } else if (ImGui::IsKeyPressed(GLFW_KEY_Y, false)) {
        redo_edit(st);
    } else if (ImGui::IsKeyPressed(GLFW_KEY_S, false)) {
        rt::Status s = save_scene(st, st.save_path);
        if (s) st.set_status(rt::str("saved ", st.save_path));
        else st.set_status(s.error().message, true);
    }
}

void draw_light_markers(EditorState& st) {
    if (!st.have_camera) return;
    const ecs::Registry& r = st.scene.registry;
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    const ImVec2 clip_min(float(st.view_x), float(st.view_y));
    const ImVec2 clip_max(float(st.view_x + st.view_w), float(st.view_y + st.view_h));
    dl->PushClipRect(clip_min, clip_max, false);
    r.each_entity([&](ecs::Entity e) {
        if (!has_position(r, e)) return;
        ImVec2 p;
        float depth = 0.0f;
        if (!to_window(st, r.get<ecs::Transform>(e).position, p, &depth) || depth <= 0.0f) return;
        if (p.x < clip_min.x || p.y < clip_min.y || p.x >= clip_max.x || p.y >= clip_max.y) return;
        widgets().record_rect("light:" + name_of(st.scene, e), ImVec2(p.x - 7.0f, p.y - 7.0f), ImVec2(p.x + 7.0f, p.y + 7.0f));
        if (!st.show_markers) return;
        const bool sel = e == st.selected;
        const ImU32 colour = sel ? IM_COL32(255, 200, 40, 255) : IM_COL32(255, 255, 255, 200);
        dl->AddCircle(p, 7.0f, IM_COL32(0, 0, 0, 200), 16, 3.0f);
        dl->AddCircle(p, 7.0f, colour, 16, sel ? 2.0f : 1.5f);
        dl->AddCircleFilled(p, 2.0f, colour, 8);
    });
    dl->PopClipRect();
    widgets().record_rect("viewport", clip_min, clip_max);
}

}  // namespace editor
