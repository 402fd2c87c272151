#include "render/cpu/heightfield_reference.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <tbb/parallel_for.h>

#include "render/cpu/cpu_surface.h"
#include "runtime/process.h"
#include "runtime/quadrature.h"
#include "shared/lights.h"
#include "shared/random.h"
#include "shared/sampling.h"

namespace render::cpu {
namespace {

constexpr double k_pi_d = 3.14159265358979323846;

glm::vec3 terrain_dir(const TerrainSnapshot& t, float phi, float s) {
    const float c = std::sqrt(std::max(0.0f, 1.0f - s * s));
    return glm::normalize(glm::mat3(t.frame) * glm::vec3(c * std::cos(phi), s, c * std::sin(phi)));
}

float rand01(uint32_t pixel, uint32_t sample, uint32_t dim, uint32_t seed) {
    return shared::u32_to_unit(shared::hash4(pixel, sample, dim, seed));
}

}  // namespace

glm::vec3 terrain_point(const TerrainSnapshot& t, glm::vec2 sample, float lift) {
    const rt::HeightFieldData& h = *t.heights;
    const float x = std::clamp(sample.x, 0.0f, float(h.width - 1)), z = std::clamp(sample.y, 0.0f, float(h.depth - 1));
    const int x0 = std::min(int(x), h.width - 2), z0 = std::min(int(z), h.depth - 2);
    const float tx = x - float(x0), tz = z - float(z0);
    auto at = [&](int i, int j) { return h.heights[size_t(j) * h.width + i]; };
    const float v = (at(x0, z0) * (1 - tx) + at(x0 + 1, z0) * tx) * (1 - tz) +
                    (at(x0, z0 + 1) * (1 - tx) + at(x0 + 1, z0 + 1) * tx) * tz;
    return glm::vec3(t.frame * glm::vec4(x * t.cell, v * t.height_scale + lift, z * t.cell, 1.0f));
}

float reference_horizon_sin(const RayScene& rays, const TerrainSnapshot& t, glm::vec2 sample, float phi, int iterations) {
    const glm::vec3 p = terrain_point(t, sample, 1e-3f * t.cell);
    auto blocked = [&](float s) {
        return rays.occluded(shared::make_ray(p, 0.0f, terrain_dir(t, phi, s), shared::k_infinite_distance));
    };
    if (blocked(1.0f)) return 1.0f;
    float lo = -1.0f, hi = 1.0f;
    for (int k = 0; k < iterations; ++k) {
        const float mid = 0.5f * (lo + hi);
        (blocked(mid) ? lo : hi) = mid;
    }
    return 0.5f * (lo + hi);
}

shared::HfSh reference_visibility_sh(const RayScene& rays, const TerrainSnapshot& t, glm::vec2 sample, int azimuths) {
    static const auto nodes = [] {
        std::pair<std::vector<double>, std::vector<double>> n;
        rt::gauss_legendre(24, 0.0, 1.0, n.first, n.second);
        return n;
    }();
    std::vector<float> horizon(static_cast<size_t>(azimuths), 0.0f);
    tbb::parallel_for(0, azimuths, [&](int k) {
        rt::set_flush_denormals_on_this_thread();
        horizon[size_t(k)] = reference_horizon_sin(rays, t, sample, float(2.0 * k_pi_d * (k + 0.5) / azimuths), 30);
    });
    double acc[16] = {};
    const double dphi = 2.0 * k_pi_d / azimuths;
    for (int k = 0; k < azimuths; ++k) {
        const double phi = 2.0 * k_pi_d * (k + 0.5) / azimuths;
        const double theta_h = std::acos(std::clamp(double(horizon[size_t(k)]), -1.0, 1.0));
        for (size_t q = 0; q < nodes.first.size(); ++q) {
            const double th = nodes.first[q] * theta_h, w = nodes.second[q] * theta_h * std::sin(th) * dphi;
            const glm::vec3 d(float(std::sin(th) * std::cos(phi)), float(std::sin(th) * std::sin(phi)),
                              float(std::cos(th)));
            const shared::HfSh y = shared::hf_sh_eval(d);
            for (int i = 0; i < 16; ++i) acc[i] += w * y.c[i];
        }
    }
    shared::HfSh out;
    for (int i = 0; i < 16; ++i) out.c[i] = float(acc[i]);
    return out;
}

TerrainReference reference_terrain_gi(const FrameSnapshot& snap, const GBufferImages& g, const RayScene& rays,
                                      const TerrainReferenceOptions& opt) {
    TerrainReference out;
    out.gi = rt::Image(snap.width, snap.height);
    out.sky = rt::Image(snap.width, snap.height);
    out.indirect = rt::Image(snap.width, snap.height);
    std::vector<float> ids;
    std::vector<glm::vec3> ups;  // each terrain's up (world)
    for (const TerrainSnapshot& t : snap.terrains) {
        ids.push_back(float(t.instance + 1));
        ups.push_back(glm::vec3(t.frame[1]));
    }
    const float eps = snap.ray_epsilon;
    tbb::parallel_for(0, snap.height, [&](int y) {
        rt::set_flush_denormals_on_this_thread();
        for (int x = 0; x < snap.width; ++x) {
            const auto it = std::find(ids.begin(), ids.end(), g.ids.pixel(x, y)[0]);
            if (it == ids.end()) continue;
            const float* pp = g.position.pixel(x, y);
            const float* pn = g.normal.pixel(x, y);
            const float* pa = g.albedo.pixel(x, y);
            const glm::vec3 x0(pp[0], pp[1], pp[2]), albedo0(pa[0], pa[1], pa[2]);
            // The interpolated vertex normal of a height field points up; undo the G-buffer's turn-over at creases
            // (as hf_shade_pixel does).
            glm::vec3 n0(pn[0], pn[1], pn[2]);
            if (glm::dot(n0, ups[size_t(it - ids.begin())]) < 0.0f) n0 = -n0;
            const uint32_t pixel = uint32_t(y) * uint32_t(snap.width) + uint32_t(x);
            glm::dvec3 sky(0.0), ind(0.0);
            for (int s = 0; s < opt.spp; ++s) {
                uint32_t dim = 0;
                auto next = [&] { return rand01(pixel, uint32_t(s), dim++, opt.seed); };
                glm::vec3 pos = x0, n = n0, beta = albedo0;  // cosine sampling: f·cos/pdf = albedo
                for (int depth = 0;; ++depth) {
                    const float u1 = next(), u2 = next();
                    const glm::vec3 d = shared::to_world(shared::sample_cosine_hemisphere(glm::vec2(u1, u2)), n);
                    const glm::vec3 o = shared::offset_ray_origin(pos, n, d, eps);
                    const shared::Hit hit = rays.intersect(shared::make_ray(o, 0.0f, d, shared::k_infinite_distance));
                    if (hit.prim == shared::k_no_hit) {
                        const glm::dvec3 l = glm::dvec3(beta * environment_radiance(snap.environment, d));
                        (depth == 0 ? sky : ind) += l;
                        break;
                    }
                    if (depth >= opt.bounces) break;
                    const shared::Surface surf = resolve_hit(snap, o, d, hit);
                    const shared::GpuInstance& inst = snap.instances[hit.instance];
                    const shared::GpuMaterial& m = snap.materials[inst.material];
                    const glm::vec3 a = material_albedo(snap, m, surf.uv);
                    glm::vec3 l = m.emission;
                    for (uint32_t li = 0; li < snap.lights.size(); ++li) {
                        const float v1 = next(), v2 = next();
                        const shared::LightSample ls =
                            shared::sample_light(snap.lights[li], surf.position, surf.normal, a, glm::vec2(v1, v2), 1.0f);
                        if (!(ls.contribution.x + ls.contribution.y + ls.contribution.z > 0.0f)) continue;
                        if (!rays.occluded(shared::light_shadow_ray(ls, surf.position, surf.normal, eps))) l += ls.contribution;
                    }
                    ind += glm::dvec3(beta * l);
                    pos = surf.position;
                    n = surf.normal;
                    beta *= a;
                }
            }
            const glm::vec3 sv(sky / double(opt.spp)), iv(ind / double(opt.spp));
            for (int k = 0; k < 3; ++k) {
                out.sky.pixel(x, y)[k] = sv[k];
                out.indirect.pixel(x, y)[k] = iv[k];
                out.gi.pixel(x, y)[k] = sv[k] + iv[k];
            }
            out.sky.pixel(x, y)[3] = out.indirect.pixel(x, y)[3] = out.gi.pixel(x, y)[3] = 1.0f;
        }
    });
    return out;
}

}  // namespace render::cpu
