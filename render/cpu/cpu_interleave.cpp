#include "render/cpu/cpu_interleave.h"

#include <tbb/parallel_for.h>

namespace render::cpu {

rt::Image cpu_deinterleave(const rt::Image& screen, const shared::InterleaveLayout& l) {
    const int w = int(shared::interleave_image_width(l)), h = int(shared::interleave_image_height(l));
    rt::Image out(w, h);
    std::fill(out.rgba.begin(), out.rgba.end(), 0.0f);
    if (screen.rgba.empty()) return out;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const glm::uvec2 s = shared::interleave_screen_pixel(l, glm::uvec2(x, y));
            if (s.x >= l.width || s.y >= l.height) continue;
            const size_t src = (size_t(s.y) * l.width + s.x) * 4, dst = (size_t(y) * w + x) * 4;
            for (int c = 0; c < 4; ++c) out.rgba[dst + c] = screen.rgba[src + c];
        }
    return out;
}

GBufferImages cpu_deinterleave(const GBufferImages& g, const shared::InterleaveLayout& l) {
    GBufferImages out;
    out.ids = cpu_deinterleave(g.ids, l);
    out.position = cpu_deinterleave(g.position, l);
    out.normal = cpu_deinterleave(g.normal, l);
    out.albedo = cpu_deinterleave(g.albedo, l);
    out.emission = cpu_deinterleave(g.emission, l);
    out.motion = cpu_deinterleave(g.motion, l);
    return out;
}

rt::Image cpu_reinterleave(const rt::Image& tiles, const shared::InterleaveLayout& l) {
    rt::Image out(int(l.width), int(l.height));
    const uint32_t tw = shared::interleave_image_width(l);
    for (uint32_t y = 0; y < l.height; ++y)
        for (uint32_t x = 0; x < l.width; ++x) {
            const glm::uvec2 d = shared::interleave_tile_pixel(l, glm::uvec2(x, y));
            const size_t src = (size_t(d.y) * tw + d.x) * 4, dst = (size_t(y) * l.width + x) * 4;
            for (int c = 0; c < 4; ++c) out.rgba[dst + c] = tiles.rgba[src + c];
        }
    return out;
}

namespace {

// One axis of the filter (filter.comp): the same walk, taps and order of additions.
std::vector<rt::Image> filter_axis(const GBufferImages& g, const std::vector<const rt::Image*>& in, int axis,
                                   float dz, float dn) {
    const int w = g.position.width, h = g.position.height;
    std::vector<rt::Image> out;
    for (const rt::Image* im : in) out.push_back(*im);
    auto rgb = [](const rt::Image& im, size_t i) { return glm::vec3(im.rgba[i * 4], im.rgba[i * 4 + 1], im.rgba[i * 4 + 2]); };
    tbb::parallel_for(0, h, [&](int y) {
        for (int x = 0; x < w; ++x) {
            const size_t p = size_t(y) * w + x;
            const glm::vec3 albedo_p = rgb(g.albedo, p);
            if (!shared::interleave_filter_receiver(g.position.rgba[p * 4 + 3], albedo_p)) continue;
            const float zp = g.motion.rgba[p * 4 + 2];
            const glm::vec3 np = rgb(g.normal, p);
            std::vector<glm::vec3> sum;
            for (const rt::Image* im : in) sum.push_back(shared::interleave_demodulate(rgb(*im, p), albedo_p));
            float wsum = 1.0f;
            for (int dir = -1; dir <= 1; dir += 2) {
                float z_prev = zp;
                glm::vec3 n_prev = np;
                for (int k = 1; k <= shared::k_interleave_filter_radius; ++k) {
                    const int qx = x + (axis == 0 ? dir * k : 0), qy = y + (axis == 1 ? dir * k : 0);
                    if (qx < 0 || qy < 0 || qx >= w || qy >= h) break;
                    const size_t q = size_t(qy) * w + qx;
                    const glm::vec3 albedo_q = rgb(g.albedo, q);
                    const bool gq = shared::interleave_filter_receiver(g.position.rgba[q * 4 + 3], albedo_q);
                    const float zq = g.motion.rgba[q * 4 + 2];
                    const glm::vec3 nq = rgb(g.normal, q);
                    if (shared::interleave_discontinuity(true, gq, z_prev, zq, n_prev, nq, dz, dn)) break;
                    const float wt = shared::interleave_filter_tap(k);
                    for (size_t i = 0; i < in.size(); ++i)
                        sum[i] += wt * shared::interleave_demodulate(rgb(*in[i], q), albedo_q);
                    wsum += wt;
                    z_prev = zq;
                    n_prev = nq;
                }
            }
            for (size_t i = 0; i < in.size(); ++i) {
                const glm::vec3 v = sum[i] / wsum * albedo_p;
                out[i].rgba[p * 4] = v.x;
                out[i].rgba[p * 4 + 1] = v.y;
                out[i].rgba[p * 4 + 2] = v.z;
            }
        }
    });
    return out;
}

}  // namespace

std::vector<rt::Image> cpu_interleave_filter(const GBufferImages& g, const std::vector<const rt::Image*>& images,
                                             float depth_threshold, float normal_threshold) {
    const std::vector<rt::Image> rows = filter_axis(g, images, 0, depth_threshold, normal_threshold);
    std::vector<const rt::Image*> mid;
    for (const rt::Image& im : rows) mid.push_back(&im);
    return filter_axis(g, mid, 1, depth_threshold, normal_threshold);
}

}  // namespace render::cpu
