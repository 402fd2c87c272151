#include "render/cpu/path_tracer.h"

#include <tbb/parallel_for.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "render/cpu/cpu_surface.h"
#include "render/cpu/ray_scene.h"
#include "runtime/progress.h"
#include "runtime/process.h"
#include "shared/camera.h"
#include "shared/color.h"
#include "shared/lights.h"
#include "shared/sampling.h"

namespace render::cpu {
namespace {

// Radiance arriving along one camera ray through pixel `pixel`, sample `s`.
glm::vec3 trace_path(const FrameSnapshot& snap, const RayScene& rays, const PathTraceOptions& opt, uint32_t pixel,
                     uint32_t s, glm::vec3 origin, glm::vec3 dir) {
    shared::RngStream rng = shared::rng_stream(shared::hash3(opt.seed, pixel, s));
    glm::vec3 radiance(0.0f), throughput(1.0f);
    for (uint32_t depth = 0; depth < opt.max_depth; ++depth) {
        const shared::Hit h = rays.intersect(shared::make_ray(origin, 0.0f, dir, 3.0e38f));
        if (h.prim == shared::k_no_hit) break;
        const shared::Surface surf = resolve_hit(snap, origin, dir, h);
        const shared::GpuMaterial& m = snap.materials[snap.instances[h.instance].material];
        if (depth == 0) radiance += m.emission;
        const glm::vec3 albedo = material_albedo(snap, m, surf.uv);
        // Next-event estimation: one sample of every light.
        for (uint32_t li = 0; li < snap.lights.size(); ++li) {
            const shared::GpuLight& l = snap.lights[li];
            const float u0 = shared::rng_next(rng), u1 = shared::rng_next(rng);
            const shared::LightSample ls = shared::sample_light(l, surf.position, surf.normal, albedo, glm::vec2(u0, u1), 1.0f);
            if (!(shared::luminance(ls.contribution) > 0.0f)) continue;
            if (!rays.occluded(shared::light_shadow_ray(ls, surf.position, surf.geo_normal, snap.ray_epsilon)))
                radiance += throughput * ls.contribution;
        }
        // Bounce: cosine sampling of a Lambertian surface multiplies the throughput by its albedo.
        throughput *= albedo;
        if (depth >= 2) {
            const float q = std::min(0.95f, std::max(throughput.x, std::max(throughput.y, throughput.z)));
            if (q <= 0.0f || shared::rng_next(rng) >= q) break;
            throughput /= q;
        } else if (!(throughput.x + throughput.y + throughput.z > 0.0f)) {
            break;
        }
        const float u0 = shared::rng_next(rng), u1 = shared::rng_next(rng);
        dir = shared::to_world(shared::sample_cosine_hemisphere(glm::vec2(u0, u1)), surf.normal);
        origin = shared::offset_ray_origin(surf.position, surf.geo_normal, dir, snap.ray_epsilon);
    }
    return radiance;
}

uint64_t fnv(uint64_t h, const void* data, size_t n) {
    const auto* p = static_cast<const uint8_t*>(data);
    for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

}  // namespace

PathTraceOptions path_trace_options(const FrameSnapshot& snap) {
    PathTraceOptions o;
    o.spp = static_cast<uint32_t>(snap.settings.integer("spp"));
    o.max_depth = static_cast<uint32_t>(snap.settings.integer("pt.max_depth"));
    o.seed = snap.seed;
    return o;
}

rt::Image path_trace(const FrameSnapshot& snap, const RayScene& rays, const PathTraceOptions& opt) {
    const int w = snap.width, h = snap.height;
    std::vector<glm::dvec3> sum(size_t(w) * h, glm::dvec3(0.0));
    rt::ProgressBar bar("path tracing", "samples", double(opt.spp) * w * h);
    // Progressive: one sample per pixel per round, so the progress bar tracks the real work.
    const uint32_t per_round = std::max<uint32_t>(1, opt.spp / 64);
    for (uint32_t s0 = 0; s0 < opt.spp; s0 += per_round) {
        const uint32_t s1 = std::min(opt.spp, s0 + per_round);
        tbb::parallel_for(0, h, [&](int y) {
            rt::set_flush_denormals_on_this_thread();
            for (int x = 0; x < w; ++x) {
                const uint32_t pixel = uint32_t(y) * uint32_t(w) + uint32_t(x);
                const glm::vec3 d = shared::camera_ray_direction(snap.camera, glm::vec2(x + 0.5f, y + 0.5f));
                for (uint32_t s = s0; s < s1; ++s) {
                    const glm::vec3 l = trace_path(snap, rays, opt, pixel, s, snap.camera.position, d);
                    if (std::isfinite(l.x) && std::isfinite(l.y) && std::isfinite(l.z)) sum[pixel] += glm::dvec3(l);
                }
            }
        });
        if (opt.progress) bar.update(double(s1) * w * h);
    }
    if (opt.progress) bar.finish();
    rt::Image out(w, h);
    for (size_t i = 0; i < sum.size(); ++i) {
        const glm::dvec3 v = sum[i] / double(opt.spp);
        out.rgba[i * 4 + 0] = float(v.x);
        out.rgba[i * 4 + 1] = float(v.y);
        out.rgba[i * 4 + 2] = float(v.z);
        out.rgba[i * 4 + 3] = 1.0f;
    }
    return out;
}

uint64_t reference_key(const FrameSnapshot& snap, const PathTraceOptions& opt) {
    uint64_t h = 1469598103934665603ull;
    const char version[] = "path-tracer-1";
    h = fnv(h, version, sizeof version);
    h = fnv(h, &opt.spp, sizeof opt.spp);
    h = fnv(h, &opt.max_depth, sizeof opt.max_depth);
    h = fnv(h, &opt.seed, sizeof opt.seed);
    h = fnv(h, &snap.width, sizeof snap.width);
    h = fnv(h, &snap.height, sizeof snap.height);
    h = fnv(h, &snap.camera, sizeof snap.camera);
    h = fnv(h, snap.instances.data(), snap.instances.size() * sizeof(shared::GpuInstance));
    h = fnv(h, snap.materials.data(), snap.materials.size() * sizeof(shared::GpuMaterial));
    h = fnv(h, snap.lights.data(), snap.lights.size() * sizeof(shared::GpuLight));
    for (const auto& m : snap.meshes) {
        if (!m) continue;
        h = fnv(h, m->positions.data(), m->positions.size() * sizeof(glm::vec3));
        h = fnv(h, m->triangles.data(), m->triangles.size() * sizeof(glm::uvec3));
        h = fnv(h, m->normals.data(), m->normals.size() * sizeof(glm::vec3));
    }
    for (const auto& t : snap.textures)
        if (t) h = fnv(h, t->rgba.data(), t->rgba.size() * sizeof(float));
    const float eps = snap.ray_epsilon;
    return fnv(h, &eps, sizeof eps);
}

std::string default_cache_dir() {
    if (const char* d = std::getenv("GRIDLIGHT_CACHE_DIR")) return d;
    if (const char* x = std::getenv("XDG_CACHE_HOME")) return std::string(x) + "/gridlight";
    if (const char* home = std::getenv("HOME")) return std::string(home) + "/.cache/gridlight";
    return {};
}

rt::Result<rt::Image> path_trace_cached(const FrameSnapshot& snap, const RayScene& rays,
                                        const PathTraceOptions& opt, const std::string& cache_dir) {
    if (cache_dir.empty()) return path_trace(snap, rays, opt);
    char name[64];
    std::snprintf(name, sizeof name, "reference-%016llx.exr", static_cast<unsigned long long>(reference_key(snap, opt)));
    const std::string path = (std::filesystem::path(cache_dir) / name).string();
    if (std::filesystem::exists(path)) {
        auto cached = rt::read_image(path);
        if (cached && cached->width == snap.width && cached->height == snap.height) return std::move(*cached);
    }
    rt::Image img = path_trace(snap, rays, opt);
    std::error_code ec;
    std::filesystem::create_directories(cache_dir, ec);
    if (!ec) (void)rt::write_exr(img, path);  // a cache that cannot be written is no error
    return img;
}

}  // namespace render::cpu
