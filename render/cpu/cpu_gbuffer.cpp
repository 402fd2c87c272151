// CPU mirror of the visibility + G-buffer resolve passes: Embree primary rays through pixel centres, then
// shared::resolve_surface on the triangle hit (the GPU resolves its rasterised ids with the same function).
#include <tbb/parallel_for.h>

#include "render/cpu/cpu_renderer.h"
#include "render/cpu/cpu_surface.h"
#include "render/cpu/ray_scene.h"
#include "runtime/process.h"
#include "shared/camera.h"
#include "shared/surface.h"

namespace render::cpu {
GBufferImages cpu_gbuffer(const FrameSnapshot& snap, const RayScene& rays) {
    const int w = snap.width, h = snap.height;
    GBufferImages g;
    g.ids = rt::Image(w, h);
    g.position = rt::Image(w, h);
    g.normal = rt::Image(w, h);
    g.albedo = rt::Image(w, h);
    g.emission = rt::Image(w, h);
    g.motion = rt::Image(w, h);
    const shared::GpuCamera& cam = snap.camera;
    tbb::parallel_for(0, h, [&](int y) {
        rt::set_flush_denormals_on_this_thread();
        for (int x = 0; x < w; ++x) {
            const glm::vec3 o = cam.position;
            const glm::vec3 d = shared::camera_ray_direction(cam, glm::vec2(float(x) + 0.5f, float(y) + 0.5f));
            const shared::Hit hit = rays.intersect(shared::make_ray(o, 0.0f, d, 3.0e38f));
            if (hit.prim == shared::k_no_hit) continue;
            const shared::Surface s = resolve_hit(snap, o, d, hit);
            const shared::GpuInstance& inst = snap.instances[hit.instance];
            const shared::GpuMaterial& m = snap.materials[inst.material];
            const glm::vec2 prev = shared::reproject(cam, s.prev_position);
            const glm::vec3 a = material_albedo(snap, m, s.uv);
            float* ids = g.ids.pixel(x, y);
            ids[0] = float(hit.instance + 1);
            ids[1] = float(hit.prim);
            float* p = g.position.pixel(x, y);
            p[0] = s.position.x; p[1] = s.position.y; p[2] = s.position.z; p[3] = 1.0f;
            float* n = g.normal.pixel(x, y);
            n[0] = s.normal.x; n[1] = s.normal.y; n[2] = s.normal.z;
            float* al = g.albedo.pixel(x, y);
            al[0] = a.x; al[1] = a.y; al[2] = a.z; al[3] = 1.0f;
            float* e = g.emission.pixel(x, y);
            e[0] = m.emission.x; e[1] = m.emission.y; e[2] = m.emission.z;
            float* mv = g.motion.pixel(x, y);
            mv[0] = prev.x - (float(x) + 0.5f);
            mv[1] = prev.y - (float(y) + 0.5f);
            mv[2] = s.t * glm::length(d);
            mv[3] = shared::view_depth(cam.prev_view_proj, s.prev_position);
        }
    });
    return g;
}

}  // namespace render::cpu
