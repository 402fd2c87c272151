#include "render/cpu/cpu_temporal.h"

#include <cmath>

#include <tbb/parallel_for.h>

#include "shared/camera.h"

namespace render::cpu {
namespace {

glm::vec3 rgb(const rt::Image& im, int x, int y) {
    const float* p = im.pixel(x, y);
    return {p[0], p[1], p[2]};
}

void store(rt::Image& im, int x, int y, glm::vec4 v) {
    float* p = im.pixel(x, y);
    p[0] = v.x;
    p[1] = v.y;
    p[2] = v.z;
    p[3] = v.w;
}

}  // namespace

void cpu_temporal(const GBufferImages& g, const glm::mat4& view_proj, const rt::Image& splat, ShadowTrace& su, TemporalHistoryCpu& history,
                  shared::TemporalParams tp) {
    const int w = g.ids.width, h = g.ids.height;
    if (history.s.width != w || history.s.height != h) {
        history = TemporalHistoryCpu{rt::Image(w, h), rt::Image(w, h), rt::Image(w, h), rt::Image(w, h), false};
    }
    tp.history_valid = history.valid ? 1u : 0u;
    tp.width = uint32_t(w);
    tp.height = uint32_t(h);
    TemporalHistoryCpu next{rt::Image(w, h), rt::Image(w, h), rt::Image(w, h), rt::Image(w, h), true};
    const TemporalHistoryCpu& prev = history;
    auto instance_at = [](const rt::Image& im, int x, int y) { return uint32_t(im.pixel(x, y)[0]); };
    auto tap_ok = [&](glm::ivec2 t, uint32_t instance, glm::vec3 n, float z) {
        if (t.x < 0 || t.y < 0 || t.x >= w || t.y >= h) return false;
        const float* ps = prev.surface.pixel(t.x, t.y);
        return shared::temporal_tap_ok(tp, instance, n, z, instance_at(prev.state, t.x, t.y),
                                       glm::vec3(ps[0], ps[1], ps[2]), ps[3]);
    };
    tbb::parallel_for(0, h, [&](int y) {
        for (int x = 0; x < w; ++x) {
            const uint32_t instance = instance_at(g.ids, x, y);
            const glm::vec3 s = rgb(su.s, x, y), u = rgb(su.u, x, y);
            if (instance == 0u) {
                store(next.s, x, y, glm::vec4(s, 1.0f));
                store(next.u, x, y, glm::vec4(u, 1.0f));
                continue;   // surface and state stay zero
            }
            const glm::vec3 n = rgb(g.normal, x, y);
            const float* m = g.motion.pixel(x, y);
            const glm::vec2 q = glm::vec2(float(x), float(y)) + glm::vec2(0.5f) + glm::vec2(m[0], m[1]);
            bool kept = false;
            uint32_t previous_length = 0;
            float previous_splat = 0.0f;
            const float current_splat = shared::luminance(rgb(splat, x, y));
            glm::vec3 hs(0.0f), hu(0.0f);
            const glm::ivec2 nearest(int(std::floor(q.x)), int(std::floor(q.y)));
            if (tp.history_valid != 0u && tap_ok(nearest, instance, n, m[3])) {
                previous_length = uint32_t(prev.state.pixel(nearest.x, nearest.y)[1]);
                previous_splat = prev.state.pixel(nearest.x, nearest.y)[2];
                const glm::vec2 o = q - glm::vec2(0.5f);
                const glm::ivec2 base(int(std::floor(o.x)), int(std::floor(o.y)));
                const glm::vec2 f = o - glm::vec2(base);
                float wsum = 0.0f;
                for (uint32_t i = 0; i < 4; ++i) {
                    const glm::ivec2 t = base + glm::ivec2(int(i & 1u), int(i >> 1u));
                    if (!tap_ok(t, instance, n, m[3])) continue;
                    const float wt = shared::temporal_bilinear(f, i);
                    hs += wt * rgb(prev.s, t.x, t.y);
                    hu += wt * rgb(prev.u, t.x, t.y);
                    wsum += wt;
                }
                kept = wsum > 1e-4f;
                if (kept) {
                    hs /= wsum;
                    hu /= wsum;
                }
            }
            if (kept && shared::temporal_light_reset(tp, previous_splat, current_splat)) kept = false;
            glm::vec3 ms(0.0f), ms2(0.0f), mu(0.0f), mu2(0.0f), fs(0.0f), fu(0.0f);
            float count = 0.0f, same = 0.0f;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int tx = x + dx, ty = y + dy;
                    if (tx < 0 || ty < 0 || tx >= w || ty >= h) continue;
                    const uint32_t it = instance_at(g.ids, tx, ty);
                    if (it == 0u) continue;
                    const glm::vec3 a = rgb(su.s, tx, ty), b = rgb(su.u, tx, ty);
                    ms += a;
                    ms2 += a * a;
                    mu += b;
                    mu2 += b * b;
                    count += 1.0f;
                    if (shared::temporal_tap_ok(tp, instance, n, m[2], it, rgb(g.normal, tx, ty),
                                                g.motion.pixel(tx, ty)[2])) {
                        fs += a;
                        fu += b;
                        same += 1.0f;
                    }
                }
            if (kept) {
                hs = shared::temporal_clamp(tp, hs, ms / count, ms2 / count);
                hu = shared::temporal_clamp(tp, hu, mu / count, mu2 / count);
            }
            const uint32_t len = shared::temporal_length(tp, kept, previous_length);
            glm::vec3 cs = s, cu = u;
            if (shared::temporal_fix(tp, len)) {
                cs = fs / same;
                cu = fu / same;
            }
            store(next.s, x, y, glm::vec4(shared::temporal_blend(hs, cs, len), 1.0f));
            store(next.u, x, y, glm::vec4(shared::temporal_blend(hu, cu, len), 1.0f));
            const glm::vec3 pos = rgb(g.position, x, y);
            store(next.surface, x, y, glm::vec4(n, shared::view_depth(view_proj, pos)));
            store(next.state, x, y, glm::vec4(float(instance), float(len), current_splat, 0.0f));
        }
    });
    su.s = next.s;
    su.u = next.u;
    history = std::move(next);
}

}  // namespace render::cpu
