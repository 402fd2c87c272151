// CPU mirror of the direct-light pass: the same light samples (shared/lights.h, counter-based random numbers)
// and the same shadow rays, traced by Embree; many-light members are left out, as on the GPU.
#include <tbb/parallel_for.h>

#include "render/cpu/cpu_renderer.h"
#include "render/cpu/ray_scene.h"
#include "render/lgh/many_lights.h"
#include "runtime/process.h"
#include "shared/color.h"
#include "shared/lights.h"
#include "shared/random.h"

namespace render::cpu {

rt::Image cpu_direct(const FrameSnapshot& snap, const GBufferImages& g, const RayScene* rays) {
    const int w = snap.width, h = snap.height;
    rt::Image out(w, h);
    const bool shadows = snap.settings.boolean("direct.shadows") && rays;
    const uint32_t area_samples = static_cast<uint32_t>(snap.settings.integer("direct.area_samples"));
    const lgh::ManyLights many = lgh::many_light_members(snap);   // lit through their own hierarchy
    tbb::parallel_for(0, h, [&](int y) {
        rt::set_flush_denormals_on_this_thread();
        for (int x = 0; x < w; ++x) {
            float* o = out.pixel(x, y);
            o[3] = 1.0f;
            const GBufferReceiver rc = gbuffer_receiver(g, x, y);
            if (!rc.valid) continue;
            const glm::vec3 p = rc.position, n = rc.normal, albedo = rc.albedo;
            const uint32_t pixel = uint32_t(y) * uint32_t(w) + uint32_t(x);
            glm::vec3 sum(0.0f);
            for (uint32_t li = 0; li < snap.lights.size(); ++li) {
                if (many.is_member(li)) continue;
                const shared::GpuLight& l = snap.lights[li];
                const uint32_t count = shared::light_sample_count(l, area_samples);
                const uint32_t key = shared::hash3(pixel, li, snap.seed);
                for (uint32_t s = 0; s < count; ++s) {
                    const glm::vec2 u = shared::stratified_sample(s, count, key);
                    const shared::LightSample ls = shared::sample_light(l, p, n, albedo, u, 1.0f / float(count));
                    if (!(shared::luminance(ls.contribution) > 0.0f)) continue;
                    float visible = 1.0f;
                    if (shadows) {
                        visible = rays->occluded(shared::light_shadow_ray(ls, p, n, snap.ray_epsilon)) ? 0.0f : 1.0f;
                    }
                    sum += ls.contribution * visible;
                }
            }
            o[0] = sum.x;
            o[1] = sum.y;
            o[2] = sum.z;
        }
    });
    return out;
}

}  // namespace render::cpu
