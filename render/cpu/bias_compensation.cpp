#include "render/cpu/bias_compensation.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>

#include "render/cpu/cpu_renderer.h"
#include "render/cpu/cpu_surface.h"
#include "render/cpu/ray_scene.h"
#include "render/vpl_plan.h"
#include "runtime/process.h"
#include "shared/color.h"
#include "shared/lights.h"
#include "shared/random.h"
#include "shared/sampling.h"

namespace render::cpu {
namespace {

constexpr uint32_t k_stream_tag = 0x62633031u;   // keeps these random numbers apart from the other passes'

// The VPLs whose light a gathered point at one depth stands for, sampled in proportion to their flux.
struct VplPool {
    std::vector<uint32_t> index;   // into the frame's VPLs
    std::vector<double> cdf;       // running sum of the luminance of their flux
    double total = 0.0;

    void add(uint32_t i, double weight) {
        total += weight;
        index.push_back(i);
        cdf.push_back(total);
    }
    // The VPL for u in [0, 1) and its probability.
    uint32_t pick(float u, double* p) const {
        const auto it = std::upper_bound(cdf.begin(), cdf.end(), double(u) * total);
        const size_t k = std::min<size_t>(size_t(it - cdf.begin()), cdf.size() - 1);
        *p = (cdf[k] - (k > 0 ? cdf[k - 1] : 0.0)) / total;
        return index[k];
    }
};

struct Gatherer {
    const FrameSnapshot& snap;
    const std::vector<shared::Vpl>& vpls;
    const RayScene& rays;
    const CompensationOptions& opt;
    float eps2;
    uint32_t max_depth;                          // the emitters' most bounces
    std::vector<VplPool> pools;                  // [k]: VPLs with bounce <= their emitter's bounces - 1 - k
    std::vector<std::vector<uint32_t>> lights;   // [k]: lights of the emitters with at least k bounces

    // The bounded VPL sum at y over pool k, estimated from opt.vpl_samples flux-proportional samples.
    glm::vec3 vpl_sum(const VplPool& pool, const shared::Surface& s, glm::vec3 albedo, shared::RngStream& rng,
                      uint64_t& ray_count) const {
        if (pool.index.empty() || !(pool.total > 0.0)) return glm::vec3(0.0f);
        glm::vec3 sum(0.0f);
        for (uint32_t m = 0; m < opt.vpl_samples; ++m) {
            double p = 0.0;
            const shared::Vpl& v = vpls[pool.pick(shared::rng_next(rng), &p)];
            if (!(p > 0.0)) continue;
            const glm::vec3 c = shared::vpl_contribution(v, s.position, s.normal, albedo, eps2);
            if (!(c.x + c.y + c.z > 0.0f)) continue;
            ++ray_count;
            if (rays.occluded(shared::point_shadow_ray(s.position, s.geo_normal, v.position, snap.ray_epsilon))) continue;
            sum += c * float(1.0 / (p * opt.vpl_samples));
        }
        return sum;
    }

    // The direct light at y of the lights `light_indices`, one next-event sample each (as the path tracer).
    glm::vec3 direct(const std::vector<uint32_t>& light_indices, const shared::Surface& s, glm::vec3 albedo,
                     shared::RngStream& rng, uint64_t& ray_count) const {
        glm::vec3 sum(0.0f);
        for (uint32_t li : light_indices) {
            const float u0 = shared::rng_next(rng), u1 = shared::rng_next(rng);
            const shared::LightSample ls = shared::sample_light(snap.lights[li], s.position, s.normal, albedo,
                                                                glm::vec2(u0, u1), 1.0f);
            if (!(shared::luminance(ls.contribution) > 0.0f)) continue;
            ++ray_count;
            if (!rays.occluded(shared::light_shadow_ray(ls, s.position, s.geo_normal, snap.ray_epsilon)))
                sum += ls.contribution;
        }
        return sum;
    }

    // One gather path from pixel point x: the compensation radiance; *removed gets the first step's removed
    // fraction.
    glm::vec3 path(glm::vec3 x, glm::vec3 n, glm::vec3 albedo, shared::RngStream& rng, float* removed,
                   uint64_t& gathers, uint64_t& ray_count) const {
        glm::vec3 radiance(0.0f), throughput = albedo;   // cosine sampling: (ρ/π)·cosθ / (cosθ/π) = ρ
        glm::vec3 offset_normal = n;   // the G-buffer holds no geometric normal: the pixel's offset uses its normal
        *removed = 0.0f;
        for (uint32_t k = 1; k <= max_depth; ++k) {
            const float u0 = shared::rng_next(rng), u1 = shared::rng_next(rng);
            const glm::vec3 dir = shared::to_world(shared::sample_cosine_hemisphere(glm::vec2(u0, u1)), n);
            const glm::vec3 origin = shared::offset_ray_origin(x, offset_normal, dir, snap.ray_epsilon);
            ++ray_count;
            const shared::Hit h = rays.intersect(shared::make_ray(origin, 0.0f, dir, 3.0e38f));
            if (h.prim == shared::k_no_hit) break;
            const shared::Surface s = resolve_hit(snap, origin, dir, h);
            const float d = s.t * glm::length(dir);
            const float w = shared::g_bound_removed_fraction(d * d, eps2);
            if (k == 1) *removed = w;
            const float q = std::min(1.0f, w / opt.roulette_fraction);
            if (!(q > 0.0f) || shared::rng_next(rng) >= q) break;
            throughput *= w / q;
            const glm::vec3 a = material_albedo(snap, snap.materials[snap.instances[h.instance].material], s.uv);
            ++gathers;
            radiance += throughput * (direct(lights[k], s, a, rng, ray_count) + vpl_sum(pools[k], s, a, rng, ray_count));
            throughput *= a;
            if (!(throughput.x + throughput.y + throughput.z > 0.0f)) break;
            x = s.position;
            n = s.normal;
            offset_normal = s.geo_normal;
        }
        return radiance;
    }
};

}  // namespace

CompensationOptions compensation_options(const FrameSnapshot& snap) {
    CompensationOptions o;
    o.spp = static_cast<uint32_t>(snap.settings.integer("ir.compensation_spp"));
    o.seed = snap.seed;
    return o;
}

rt::Result<Compensation> cpu_bias_compensation(const FrameSnapshot& snap, const GBufferImages& g,
                                               const std::vector<shared::Vpl>& vpls, const RayScene& rays,
                                               const CompensationOptions& opt) {
    GL_TRY_ASSIGN(const VplPlan plan, plan_vpl_paths(snap));
    const float eps = static_cast<float>(snap.settings.real("lgh.epsilon")) * snap.scene_radius;
    Gatherer gth{snap, vpls, rays, opt, eps * eps, 0, {}, {}};
    for (const shared::GpuEmitter& e : plan.emitters) gth.max_depth = std::max(gth.max_depth, e.max_bounces);
    gth.pools.resize(gth.max_depth + 1);
    gth.lights.resize(gth.max_depth + 1);
    for (uint32_t k = 1; k <= gth.max_depth; ++k)
        for (const shared::GpuEmitter& e : plan.emitters)
            if (e.max_bounces >= k) gth.lights[k].push_back(e.light);
    for (uint32_t i = 0; i < vpls.size(); ++i) {
        const shared::Vpl& v = vpls[i];
        if (v.emitter >= plan.emitters.size()) continue;
        const shared::GpuEmitter& e = plan.emitters[v.emitter];
        const uint32_t bounce = (v.slot - e.first_slot) % e.max_bounces;
        const double lum = shared::luminance(v.flux);
        if (!(lum > 0.0)) continue;
        // A VPL of bounce b stands for light that left the emitter b + 1 reflections ago; at gather depth k it
        // is wanted when b + 1 + k <= the emitter's bounces.
        for (uint32_t k = 1; k + bounce + 1 <= e.max_bounces; ++k) gth.pools[k].add(i, lum);
    }

    const int w = snap.width, h = snap.height;
    Compensation out;
    out.radiance = rt::Image(w, h);
    out.removed = rt::Image(w, h);
    std::atomic<uint64_t> gathers{0}, ray_count{0};
    tbb::parallel_for(0, h, [&](int y) {
        rt::set_flush_denormals_on_this_thread();
        uint64_t row_gathers = 0, row_rays = 0;
        for (int x = 0; x < w; ++x) {
            float* o = out.radiance.pixel(x, y);
            float* r = out.removed.pixel(x, y);
            o[3] = r[3] = 1.0f;
            const GBufferReceiver rc = gbuffer_receiver(g, x, y);
            if (!rc.valid || gth.max_depth == 0 || opt.spp == 0) continue;
            const uint32_t pixel = uint32_t(y) * uint32_t(w) + uint32_t(x);
            glm::vec3 sum(0.0f);
            float removed_sum = 0.0f;
            for (uint32_t s = 0; s < opt.spp; ++s) {
                shared::RngStream rng = shared::rng_stream(shared::hash4(opt.seed, k_stream_tag, pixel, s));
                float removed = 0.0f;
                const glm::vec3 c = gth.path(rc.position, rc.normal, rc.albedo, rng, &removed, row_gathers, row_rays);
                if (std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z)) sum += c;
                removed_sum += removed;
            }
            const float inv = 1.0f / float(opt.spp);
            for (int k = 0; k < 3; ++k) {
                o[k] = sum[k] * inv;
                r[k] = removed_sum * inv;
            }
        }
        gathers += row_gathers;
        ray_count += row_rays;
    });
    out.gathers = gathers.load();
    out.rays = ray_count.load();
    return out;
}

}  // namespace render::cpu
