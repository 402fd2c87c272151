#include "render/cpu/cpu_lgh_shadow.h"

#include <tbb/parallel_for.h>

#include <cmath>
#include <cstring>

#include "render/cpu/cpu_lgh_splat.h"
#include "render/cpu/lgh_light_index.h"
#include "render/cpu/ray_scene.h"
#include "shared/lights.h"
#include "shared/ray.h"

namespace render::cpu {
namespace {

glm::vec3 rgb_at(const rt::Image& im, size_t i) { return {im.rgba[i * 4], im.rgba[i * 4 + 1], im.rgba[i * 4 + 2]}; }

void set_rgb(rt::Image& im, size_t i, glm::vec3 v) {
    im.rgba[i * 4] = v.x;
    im.rgba[i * 4 + 1] = v.y;
    im.rgba[i * 4 + 2] = v.z;
    im.rgba[i * 4 + 3] = 1.0f;
}

}  // namespace

ShadowSelection cpu_shadow_select(const GBufferImages& g, std::span<const shared::GridLight> lights,
                                  const shared::SplatParams& sp, const shared::ShadowParams& shp,
                                  const shared::InterleaveLayout* interleave) {
    const int w = g.position.width, h = g.position.height;
    const uint32_t n = interleave ? interleave->n : 1u;
    const float scale = shared::interleave_scale(n);
    const std::vector<uint32_t> light_tiles = interleave_light_tiles(lights, n);
    const uint32_t k = shp.samples;
    ShadowSelection sel;
    sel.samples = k;
    sel.slots.assign(size_t(w) * h * k, ~uint64_t(0));
    sel.sums.assign(size_t(w) * h * k, 0.0f);
    std::vector<std::vector<glm::vec3>> centres(shared::k_lgh_max_levels + 1);
    std::vector<std::vector<uint32_t>> ids(shared::k_lgh_max_levels + 1);
    for (uint32_t i = 0; i < lights.size(); ++i) {
        const uint32_t l = lights[i].level;
        if (l < shp.min_level || l > shared::k_lgh_max_levels) continue;
        centres[l].push_back(lights[i].centre);
        ids[l].push_back(i);
    }
    std::vector<LghLightIndex> index;
    for (uint32_t l = 0; l < centres.size(); ++l)
        index.emplace_back(std::move(centres[l]), std::move(ids[l]), shared::lgh_splat_support(sp, l));
    tbb::parallel_for(0, h, [&](int y) {
        for (int x = 0; x < w; ++x) {
            const size_t i = size_t(y) * w + x;
            if (!(g.position.rgba[i * 4 + 3] > 0.0f)) continue;
            const glm::vec3 p = rgb_at(g.position, i), nr = rgb_at(g.normal, i), a = rgb_at(g.albedo, i);
            const uint32_t tile = interleave ? shared::interleave_pixel_tile(*interleave, glm::uvec2(x, y)) : 0u;
            const uint32_t pixel = interleave ? shared::interleave_hash_pixel(*interleave, glm::uvec2(x, y)) : uint32_t(i);
            for (const LghLightIndex& li : index)
                li.for_each_near(p, [&](uint32_t id) {
                    if (light_tiles[id] != tile) return;
                    const shared::GridLight& gl = lights[id];
                    const glm::vec3 intensity = gl.intensity * scale;
                    // The splat's test: only lights that add light here are candidates.
                    const glm::vec3 c = shared::lgh_splat_radiance(sp, gl.level, gl.centre, gl.normal, gl.normal_abs, intensity,
                                                                         p, nr, a);
                    if (!(c.x + c.y + c.z > 0.0f)) return;
                    for (uint32_t m = 0; m < k; ++m) {
                        const shared::ShadowCandidate cand =
                            shared::shadow_candidate(sp, shp, pixel, m, id, gl, intensity, p, nr, a);
                        if (!(cand.weight > 0.0f)) continue;
                        sel.sums[i * k + m] += cand.weight;
                        const uint64_t key = (uint64_t(shared::shadow_key_bits(cand)) << 32) | id;
                        uint64_t& slot = sel.slots[i * k + m];
                        if (key < slot) slot = key;
                    }
                });
        }
    });
    return sel;
}

ShadowTrace cpu_shadow_trace(const GBufferImages& g, std::span<const shared::GridLight> lights,
                             const ShadowSelection& sel, const shared::SplatParams& sp,
                             const shared::ShadowParams& shp, const RayScene& rays, float ray_epsilon,
                             const shared::InterleaveLayout* interleave) {
    const int w = g.position.width, h = g.position.height;
    const float scale = shared::interleave_scale(interleave ? interleave->n : 1u);
    ShadowTrace out{rt::Image(w, h), rt::Image(w, h)};
    const uint32_t k = sel.samples;
    tbb::parallel_for(0, h, [&](int y) {
        for (int x = 0; x < w; ++x) {
            const size_t i = size_t(y) * w + x;
            glm::vec3 s(0.0f), u(0.0f);
            if (g.position.rgba[i * 4 + 3] > 0.0f) {
                const glm::vec3 p = rgb_at(g.position, i), n = rgb_at(g.normal, i), a = rgb_at(g.albedo, i);
                for (uint32_t m = 0; m < k; ++m) {
                    const uint64_t slot = sel.slots[i * k + m];
                    if (slot == ~uint64_t(0)) continue;
                    const uint32_t id = uint32_t(slot & 0xffffffffu);
                    if (id >= lights.size()) continue;
                    const shared::GridLight& gl = lights[id];
                    const uint32_t pixel =
                        interleave ? shared::interleave_hash_pixel(*interleave, glm::uvec2(x, y)) : uint32_t(i);
                    const shared::ShadowCandidate c =
                        shared::shadow_candidate(sp, shp, pixel, m, id, gl, gl.intensity * scale, p, n, a);
                    const glm::vec3 ue = shared::shadow_unshadowed_estimate(c, sel.sums[i * k + m]);
                    if (!(ue.x + ue.y + ue.z > 0.0f)) continue;
                    u += ue;
                    const glm::vec3 to_light = c.position - p;
                    const float d = glm::length(to_light);
                    const glm::vec3 dir = to_light / d;
                    const glm::vec3 o = shared::offset_ray_origin(p, n, dir, ray_epsilon);
                    const float tmax = shared::shadow_ray_length(d, gl.spread, ray_epsilon);
                    if (!rays.occluded(shared::make_ray(o, 0.0f, dir, tmax))) s += ue;
                }
                const float inv = 1.0f / float(std::max(k, 1u));
                s *= inv;
                u *= inv;
            }
            set_rgb(out.s, i, s);
            set_rgb(out.u, i, u);
        }
    });
    return out;
}

rt::Image cpu_shadow_denoise(const GBufferImages& g, const rt::Image& splat, const ShadowTrace& su, uint32_t steps) {
    const int w = g.position.width, h = g.position.height;
    rt::Image s = su.s, u = su.u;
    rt::Image ns(w, h), nu(w, h), out(w, h);
    const uint32_t passes = std::max<uint32_t>(steps, 1);
    for (uint32_t it = 0; it < passes; ++it) {
        const int step = steps == 0 ? 0 : 1 << it;
        tbb::parallel_for(0, h, [&](int y) {
            for (int x = 0; x < w; ++x) {
                const size_t i = size_t(y) * w + x;
                const glm::vec3 np = rgb_at(g.normal, i);
                glm::vec3 fs(0.0f), fu(0.0f);
                if (glm::dot(np, np) > 0.0f) {
                    const float zp = g.motion.rgba[i * 4 + 2];
                    const float lp = shared::luminance(rgb_at(splat, i));
                    float wsum = 0.0f;
                    for (int dy = -2; dy <= 2; ++dy)
                        for (int dx = -2; dx <= 2; ++dx) {
                            const int qx = std::clamp(x + dx * step, 0, w - 1), qy = std::clamp(y + dy * step, 0, h - 1);
                            const size_t q = size_t(qy) * w + qx;
                            const float wq = shared::atrous_tap(dx) * shared::atrous_tap(dy) *
                                             shared::atrous_weight(zp, g.motion.rgba[q * 4 + 2], np, rgb_at(g.normal, q),
                                                                   lp, shared::luminance(rgb_at(splat, q)));
                            fs += wq * rgb_at(s, q);
                            fu += wq * rgb_at(u, q);
                            wsum += wq;
                        }
                    if (wsum > 0.0f) {
                        fs /= wsum;
                        fu /= wsum;
                    }
                }
                set_rgb(ns, i, fs);
                set_rgb(nu, i, fu);
                if (it + 1 == passes) set_rgb(out, i, rgb_at(splat, i) * shared::shadow_ratio(fs, fu));
            }
        });
        std::swap(s, ns);
        std::swap(u, nu);
    }
    return out;
}

}  // namespace render::cpu
