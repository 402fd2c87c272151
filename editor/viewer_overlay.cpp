#include "editor/viewer_overlay.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "editor/editor_state.h"
#include "render/cpu/cpu_renderer.h"
#include "shared/color.h"
#include "shared/lgh.h"
#include "shared/vpl.h"

namespace editor {

namespace {

struct Projected {
    float x = 0.0f, y = 0.0f, w = 0.0f;   // pixel position, clip w (view depth)
    bool visible = false;
};

Projected project(const EditorState& st, const glm::vec3& p) {
    const glm::vec4 c = st.camera.view_proj * glm::vec4(p, 1.0f);
    Projected o;
    o.w = c.w;
    if (c.w <= 1e-6f) return o;
    o.x = (c.x / c.w * 0.5f + 0.5f) * float(st.view_w);
    o.y = (c.y / c.w * 0.5f + 0.5f) * float(st.view_h);
    o.visible = c.z >= 0.0f && o.x >= 0.0f && o.y >= 0.0f && o.x < float(st.view_w) && o.y < float(st.view_h);
    return o;
}

void put(EditorState& st, int x, int y, const glm::vec3& rgb) {
    if (x < 0 || y < 0 || x >= st.view_w || y >= st.view_h) return;
    uint8_t* o = &st.viewport_bgra[(size_t(y) * st.view_w + x) * 4];
    o[0] = uint8_t(std::lround(std::clamp(rgb.z, 0.0f, 1.0f) * 255.0f));
    o[1] = uint8_t(std::lround(std::clamp(rgb.y, 0.0f, 1.0f) * 255.0f));
    o[2] = uint8_t(std::lround(std::clamp(rgb.x, 0.0f, 1.0f) * 255.0f));
}

void dot(EditorState& st, float cx, float cy, int r, const glm::vec3& rgb) {
    const int x0 = int(std::floor(cx)), y0 = int(std::floor(cy));
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx)
            if (dx * dx + dy * dy <= r * r) put(st, x0 + dx, y0 + dy, rgb);
}

void circle(EditorState& st, float cx, float cy, float r, const glm::vec3& rgb) {
    const int steps = std::clamp(int(r * 6.3f), 8, 2048);
    for (int i = 0; i < steps; ++i) {
        const float a = 6.2831853f * float(i) / float(steps);
        put(st, int(std::floor(cx + r * std::cos(a))), int(std::floor(cy + r * std::sin(a))), rgb);
    }
}

glm::vec3 level_colour(uint32_t level) {
    static const glm::vec3 k[] = {{1.0f, 0.3f, 0.3f}, {1.0f, 0.7f, 0.2f}, {0.9f, 1.0f, 0.2f}, {0.3f, 1.0f, 0.4f},
                                  {0.2f, 0.9f, 1.0f}, {0.4f, 0.5f, 1.0f}, {0.9f, 0.4f, 1.0f}, {1.0f, 1.0f, 1.0f}};
    return k[(level + 7) % 8];
}

// Black -> blue -> green -> yellow -> red over [0, 1].
glm::vec3 ramp(float t) {
    t = std::clamp(t, 0.0f, 1.0f);
    const glm::vec3 k[] = {{0, 0, 0}, {0.1f, 0.2f, 1.0f}, {0.1f, 0.9f, 0.2f}, {1.0f, 0.95f, 0.1f}, {1.0f, 0.1f, 0.05f}};
    const float s = t * 4.0f;
    const int i = std::min(3, int(s));
    return glm::mix(k[i], k[i + 1], s - float(i));
}

}  // namespace

bool is_overlay_stage(const std::string& stage) { return stage == "vpls" || stage == "lgh"; }

void draw_stage_overlay(EditorState& st) {
    st.overlay_points = 0;
    st.overlay_drawn = 0;
    if (!st.have_camera || st.viewport_bgra.empty()) return;
    if (st.stage == "vpls") {
        auto it = st.last.buffers.find("vpls");
        if (it == st.last.buffers.end()) return;
        const size_t n = std::min<size_t>(it->second.count, it->second.bytes.size() / sizeof(shared::Vpl));
        std::vector<shared::Vpl> vpls(n);
        if (n) std::memcpy(vpls.data(), it->second.bytes.data(), n * sizeof(shared::Vpl));
        st.overlay_points = n;
        for (const auto& v : vpls) {
            const Projected p = project(st, v.position);
            if (!p.visible) continue;
            const float m = std::max({v.flux.x, v.flux.y, v.flux.z});
            // Colour: the flux's hue at full brightness, so dim VPLs stay visible.
            const glm::vec3 c = m > 0.0f ? glm::vec3(v.flux) / m : glm::vec3(1.0f);
            dot(st, p.x, p.y, 1, c);
            st.overlay_drawn++;
        }
    } else if (st.stage == "lgh") {
        auto it = st.last.buffers.find("lgh.lights");
        if (it == st.last.buffers.end() || !st.last_snapshot) return;
        const size_t n = it->second.bytes.size() / sizeof(shared::GridLight);
        std::vector<shared::GridLight> lights(n);
        if (n) std::memcpy(lights.data(), it->second.bytes.data(), n * sizeof(shared::GridLight));
        const float alpha = float(st.scene.settings.real("lgh.alpha"));
        const float focal = std::fabs(st.last_snapshot->proj[1][1]) * 0.5f * float(st.view_h);
        st.overlay_points = n;
        for (const auto& l : lights) {
            if (st.overlay_level > 0 && int(l.level) != st.overlay_level) continue;
            const Projected p = project(st, l.centre);
            if (!p.visible) continue;
            const float r_px = alpha * l.spacing * focal / p.w;   // the blending radius r = alpha * h_l on screen
            const glm::vec3 c = level_colour(l.level);
            circle(st, p.x, p.y, std::min(r_px, 4096.0f), c * 0.8f);
            dot(st, p.x, p.y, 1, c);
            st.overlay_drawn++;
        }
    }
}

rt::Status compute_error_map(EditorState& st) {
    if (!st.last_snapshot || !st.have_frame) return rt::Error{"error map: no frame rendered yet"};
    render::cpu::CpuRenderer cpu;
    render::FrameRequest req;
    GL_TRY_ASSIGN(render::FrameOutputs ref, cpu.render(*st.last_snapshot, req));
    const rt::Image& a = st.last.final;
    const rt::Image& b = ref.final;
    if (a.width != b.width || a.height != b.height || a.width != st.view_w || a.height != st.view_h)
        return rt::Error{rt::str("error map: the GPU frame is ", a.width, "x", a.height, ", the CPU mirror's ", b.width,
                                 "x", b.height, ", the viewport ", st.view_w, "x", st.view_h)};
    double mean = 0.0;
    for (size_t i = 0; i < b.pixel_count(); ++i)
        for (int k = 0; k < 3; ++k) mean += b.rgba[i * 4 + k];
    mean /= double(b.pixel_count() * 3);
    const double eps2 = (0.01 * mean) * (0.01 * mean);
    st.error_map.assign(b.pixel_count(), 0.0f);
    double sum = 0.0;
    for (size_t i = 0; i < b.pixel_count(); ++i) {
        double e = 0.0;
        for (int k = 0; k < 3; ++k) {
            const double x = a.rgba[i * 4 + k], y = b.rgba[i * 4 + k];
            const double d = std::isfinite(x) ? x - y : 1e30;
            e += d * d / (y * y + eps2 + 1e-30);
        }
        e /= 3.0;
        st.error_map[i] = float(e);
        sum += e;
    }
    st.error_relmse = sum / double(b.pixel_count());
    st.error_map_valid = true;
    return {};
}

void draw_error_map(EditorState& st) {
    if (!st.error_map_valid || st.error_map.size() != size_t(st.view_w) * st.view_h) return;
    st.viewport_bgra.assign(size_t(st.view_w) * st.view_h * 4, 255);
    for (int y = 0; y < st.view_h; ++y)
        for (int x = 0; x < st.view_w; ++x)
            // sqrt: the relMSE term is a squared relative error; the ramp shows the relative error itself.
            put(st, x, y, ramp(std::sqrt(st.error_map[size_t(y) * st.view_w + x])));
    st.shown_stage = "error vs CPU mirror";
}

}  // namespace editor
