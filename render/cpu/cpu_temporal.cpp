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

uint32_t instance_at(const rt::Image& im, int x, int y) { return uint32_t(im.pixel(x, y)[0]); }

// The taps of last frame's history at the surface seen at q (as shaders/temporal/reproject.glsl).
struct Reprojection {
    bool kept = false;
    glm::ivec2 base{0}, nearest{0};
    float w[4] = {0, 0, 0, 0};
    float wsum = 0.0f;

    glm::vec3 gather(const rt::Image& im) const {
        glm::vec3 r(0.0f);
        for (uint32_t i = 0; i < 4; ++i)
            if (w[i] > 0.0f) r += w[i] * rgb(im, base.x + int(i & 1u), base.y + int(i >> 1u));
        return r / wsum;
    }
};

Reprojection reproject(const TemporalHistoryCpu& prev, const shared::TemporalParams& tp, glm::vec2 q,
                       uint32_t instance, glm::vec3 n, float z) {
    const int w = int(tp.width), h = int(tp.height);
    auto tap_ok = [&](glm::ivec2 t) {
        if (t.x < 0 || t.y < 0 || t.x >= w || t.y >= h) return false;
        const float* ps = prev.surface.pixel(t.x, t.y);
        return shared::temporal_tap_ok(tp, instance, n, z, instance_at(prev.state, t.x, t.y),
                                       glm::vec3(ps[0], ps[1], ps[2]), ps[3]);
    };
    Reprojection r;
    r.nearest = glm::ivec2(int(std::floor(q.x)), int(std::floor(q.y)));
    if (tp.history_valid == 0u || !tap_ok(r.nearest)) return r;
    const glm::vec2 o = q - glm::vec2(0.5f);
    r.base = glm::ivec2(int(std::floor(o.x)), int(std::floor(o.y)));
    const glm::vec2 f = o - glm::vec2(r.base);
    for (uint32_t i = 0; i < 4; ++i) {
        if (!tap_ok(r.base + glm::ivec2(int(i & 1u), int(i >> 1u)))) continue;
        r.w[i] = shared::temporal_bilinear(f, i);
        r.wsum += r.w[i];
    }
    r.kept = r.wsum > 1e-4f;
    return r;
}

glm::vec2 previous_position(const rt::Image& motion, int x, int y) {
    const float* m = motion.pixel(x, y);
    return glm::vec2(float(x), float(y)) + glm::vec2(0.5f) + glm::vec2(m[0], m[1]);
}

}  // namespace

TemporalHistoryCpu cpu_temporal(const GBufferImages& g, const glm::mat4& view_proj, const rt::Image& splat,
                                ShadowTrace& su, const TemporalHistoryCpu& previous, shared::TemporalParams tp) {
    const int w = g.ids.width, h = g.ids.height;
    const bool fits = previous.s.width == w && previous.s.height == h;
    tp.history_valid = previous.valid && fits ? 1u : 0u;
    tp.width = uint32_t(w);
    tp.height = uint32_t(h);
    TemporalHistoryCpu next{rt::Image(w, h), rt::Image(w, h), rt::Image(w, h), rt::Image(w, h), true, {}, false};
    const TemporalHistoryCpu& prev = previous;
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
            const float current_splat = shared::luminance(rgb(splat, x, y));
            const Reprojection r = reproject(prev, tp, previous_position(g.motion, x, y), instance, n, m[3]);
            bool kept = r.kept;
            uint32_t previous_length = 0;
            float previous_splat = 0.0f;
            glm::vec3 hs(0.0f), hu(0.0f);
            if (kept) {
                previous_length = uint32_t(prev.state.pixel(r.nearest.x, r.nearest.y)[1]);
                previous_splat = prev.state.pixel(r.nearest.x, r.nearest.y)[2];
                hs = r.gather(prev.s);
                hu = r.gather(prev.u);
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
    return next;
}

void cpu_temporal_indirect(const GBufferImages& g, rt::Image& indirect, const TemporalHistoryCpu& previous,
                           TemporalHistoryCpu& current, shared::TemporalParams tp) {
    const int w = g.ids.width, h = g.ids.height;
    const bool fits = previous.indirect.width == w && previous.indirect.height == h;
    tp.history_valid = previous.valid && previous.indirect_valid && fits ? 1u : 0u;
    tp.width = uint32_t(w);
    tp.height = uint32_t(h);
    rt::Image out(w, h);
    tbb::parallel_for(0, h, [&](int y) {
        for (int x = 0; x < w; ++x) {
            const glm::vec3 c = rgb(indirect, x, y);
            store(out, x, y, glm::vec4(c, 1.0f));
            const uint32_t instance = instance_at(g.ids, x, y);
            if (instance == 0u) continue;
            const Reprojection r = reproject(previous, tp, previous_position(g.motion, x, y), instance,
                                             rgb(g.normal, x, y), g.motion.pixel(x, y)[3]);
            if (!r.kept) continue;
            const uint32_t len = shared::temporal_indirect_length(
                tp, uint32_t(current.state.pixel(x, y)[1]), uint32_t(previous.indirect.pixel(r.nearest.x, r.nearest.y)[3]));
            if (len <= 1u) continue;
            glm::vec3 mean(0.0f), mean_sq(0.0f);
            float count = 0.0f;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int tx = x + dx, ty = y + dy;
                    if (tx < 0 || ty < 0 || tx >= w || ty >= h || instance_at(g.ids, tx, ty) == 0u) continue;
                    const glm::vec3 a = rgb(indirect, tx, ty);
                    mean += a;
                    mean_sq += a * a;
                    count += 1.0f;
                }
            const glm::vec3 hist = shared::temporal_clamp(tp, r.gather(previous.indirect), mean / count, mean_sq / count);
            store(out, x, y, glm::vec4(shared::temporal_blend(hist, c, len), float(len)));
        }
    });
    indirect = out;
    current.indirect = std::move(out);
    current.indirect_valid = true;
}

}  // namespace render::cpu
