// CPU mirror of VPL generation and brute-force instant radiosity: the same light paths (shared/vpl_paths.h,
// the same counter-based random numbers) traced by Embree, compacted in slot order; the same VPL sum with the
// same G-term bound and shadow rays.
#include <tbb/parallel_for.h>

#include "render/cpu/cpu_renderer.h"
#include "render/cpu/cpu_surface.h"
#include "render/cpu/ray_scene.h"
#include "runtime/process.h"
#include "shared/color.h"
#include "shared/lights.h"
#include "shared/vpl_paths.h"

namespace render::cpu {

std::vector<shared::Vpl> cpu_generate_vpls(const FrameSnapshot& snap, const VplPlan& plan, const RayScene& rays,
                                           uint32_t* overflow) {
    std::vector<shared::Vpl> slots(plan.slots);
    std::vector<uint8_t> filled(plan.slots, 0);
    const glm::vec3 center = snap.scene_bounds.center();
    tbb::parallel_for(uint32_t(0), plan.paths, [&](uint32_t path) {
        rt::set_flush_denormals_on_this_thread();
        uint32_t e = 0;
        for (uint32_t i = 0; i < plan.emitters.size(); ++i)
            if (path >= plan.emitters[i].first_path) e = i;
        const shared::GpuEmitter& em = plan.emitters[e];
        const uint32_t local_path = path - em.first_path;
        const shared::GpuLight& light = snap.lights[em.light];
        shared::RngStream rng = shared::rng_stream(shared::hash3(plan.seed, em.seed, local_path));
        const shared::PathStart start = shared::start_light_path(light, em.path_count, center, snap.scene_radius, rng);
        glm::vec3 origin = start.origin, dir = start.direction, arriving = start.flux;
        for (uint32_t b = 0; b < em.max_bounces; ++b) {
            const shared::Hit h = rays.intersect(shared::make_ray(origin, 0.0f, dir, 3.0e38f));
            if (h.prim == shared::k_no_hit) break;
            const shared::Surface s = resolve_hit(snap, origin, dir, h);
            const glm::vec3 albedo = material_albedo(snap, snap.materials[snap.instances[h.instance].material], s.uv);
            const glm::vec3 flux = shared::vpl_flux_at_hit(arriving, albedo, light, b, s.t * glm::length(dir));
            const uint32_t slot = em.first_slot + local_path * em.max_bounces + b;
            shared::Vpl& v = slots[slot];
            v.position = s.position;
            v.slot = slot;
            v.normal = s.normal;
            v.emitter = e;
            v.flux = flux;
            v.pad0 = 0;
            filled[slot] = shared::luminance(flux) > 0.0f ? 1 : 0;
            if (b + 1 >= em.max_bounces) break;
            const float q = shared::survival_probability(albedo, b);
            const float u = shared::rng_next(rng);
            if (q <= 0.0f || u >= q) break;
            arriving = flux / q;
            const float u1 = shared::rng_next(rng), u2 = shared::rng_next(rng);
            dir = shared::to_world(shared::sample_cosine_hemisphere(glm::vec2(u1, u2)), s.normal);
            origin = shared::offset_ray_origin(s.position, s.geo_normal, dir, snap.ray_epsilon);
        }
    });
    std::vector<shared::Vpl> out;
    uint32_t total = 0;
    for (uint32_t i = 0; i < plan.slots; ++i) {
        if (!filled[i]) continue;
        ++total;
        if (out.size() < plan.capacity) out.push_back(slots[i]);
    }
    if (overflow) *overflow = total - static_cast<uint32_t>(out.size());
    return out;
}

rt::Image cpu_ir(const FrameSnapshot& snap, const GBufferImages& g, const std::vector<shared::Vpl>& vpls,
                 const RayScene* rays, bool visibility) {
    const int w = snap.width, h = snap.height;
    rt::Image out(w, h);
    const float eps = static_cast<float>(snap.settings.real("lgh.epsilon")) * snap.scene_radius;
    const float eps2 = eps * eps;
    tbb::parallel_for(0, h, [&](int y) {
        rt::set_flush_denormals_on_this_thread();
        for (int x = 0; x < w; ++x) {
            float* o = out.pixel(x, y);
            o[3] = 1.0f;
            const GBufferReceiver rc = gbuffer_receiver(g, x, y);
            if (!rc.valid) continue;
            const glm::vec3 p = rc.position, n = rc.normal, albedo = rc.albedo;
            glm::vec3 sum(0.0f);
            for (const shared::Vpl& v : vpls) {
                const glm::vec3 c = shared::vpl_contribution(v, p, n, albedo, eps2);
                if (c.x + c.y + c.z <= 0.0f) continue;
                if (visibility && rays && rays->occluded(shared::point_shadow_ray(p, n, v.position, snap.ray_epsilon)))
                    continue;
                sum += c;
            }
            o[0] = sum.x;
            o[1] = sum.y;
            o[2] = sum.z;
        }
    });
    return out;
}

}  // namespace render::cpu
