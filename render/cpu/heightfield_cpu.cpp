#include "render/cpu/heightfield_cpu.h"

#include <cmath>

#include <tbb/parallel_for.h>

#include "render/cpu/cpu_surface.h"
#include "render/passes/heightfield_params.h"
#include "shared/heightfield_march.h"

namespace render::cpu {
namespace {

template <class T, class Box>
void build_pyramid(std::vector<T>& v, const shared::HfParams& P, Box box) {
    for (uint32_t l = 1; l < P.levels; ++l) {
        const uint32_t sw = P.level_w[l - 1], sd = P.level_d[l - 1], so = P.level_offset[l - 1];
        const uint32_t dw = P.level_w[l], dd = P.level_d[l], dof = P.level_offset[l];
        tbb::parallel_for(uint32_t(0), dd, [&](uint32_t y) {
            for (uint32_t x = 0; x < dw; ++x) {
                const uint32_t x0 = std::min(2 * x, sw - 1), x1 = std::min(2 * x + 1, sw - 1);
                const uint32_t y0 = std::min(2 * y, sd - 1), y1 = std::min(2 * y + 1, sd - 1);
                v[dof + y * dw + x] = box(v[so + y0 * sw + x0], v[so + y0 * sw + x1], v[so + y1 * sw + x0],
                                          v[so + y1 * sw + x1]);
            }
        });
    }
}

glm::vec4 box_vec4(glm::vec4 a, glm::vec4 b, glm::vec4 c, glm::vec4 d) {
    return glm::vec4(shared::hf_box4(a.x, b.x, c.x, d.x), shared::hf_box4(a.y, b.y, c.y, d.y),
                     shared::hf_box4(a.z, b.z, c.z, d.z), shared::hf_box4(a.w, b.w, c.w, d.w));
}

bool finite3(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

HeightfieldTerrainCpu cpu_heightfield_terrain(const FrameSnapshot& snap, const TerrainSnapshot& t) {
    HeightfieldTerrainCpu out;
    const shared::HfParams P = passes::heightfield_params(snap, t);
    out.params = P;
    const size_t entries = passes::heightfield_pyramid_entries(P), receivers = passes::heightfield_receivers(P);
    const size_t n0 = size_t(P.width) * P.depth;
    out.heights.assign(entries, 0.0f);
    for (size_t i = 0; i < n0; ++i) out.heights[i] = t.heights->heights[i] * t.height_scale;
    build_pyramid(out.heights, P, [](float a, float b, float c, float d) { return shared::hf_box4(a, b, c, d); });

    shared::HfData data;
    data.params = &out.params;
    data.heights = out.heights.data();
    data.lights = snap.lights.data();

    out.vis.assign(receivers * 16, 0.0f);
    out.sky.assign(receivers * 9, glm::vec3(0.0f));
    if (P.key_azimuths > 0) out.key.assign(receivers * 9, glm::vec3(0.0f));
    tbb::parallel_for(uint32_t(0), P.rec_d, [&](uint32_t ry) {
        for (uint32_t rx = 0; rx < P.rec_w; ++rx) {
            const size_t r = size_t(ry) * P.rec_w + rx;
            const shared::HfSh v = shared::hf_receiver_visibility(rx, ry, data);
            const shared::HfSh9Rgb sky = shared::hf_sky_product(v, data);
            for (int c = 0; c < 16; ++c) out.vis[r * 16 + c] = v.c[c];
            for (int c = 0; c < 9; ++c) out.sky[r * 9 + c] = sky.c[c];
            if (P.key_azimuths > 0) {
                const shared::HfSh9Rgb key = shared::hf_receiver_key(rx, ry, data);
                for (int c = 0; c < 9; ++c) out.key[r * 9 + c] = key.c[c];
            }
        }
    });
    data.sky = out.sky.data();

    out.indirect.assign(receivers * 9, glm::vec3(0.0f));
    out.radiance.assign(entries, glm::vec4(0.0f));
    const shared::GpuMaterial material = t.material < snap.materials.size() ? snap.materials[t.material]
                                                                            : shared::GpuMaterial{};
    std::vector<glm::vec3> previous;  // the previous bounce's indirect SH
    for (uint32_t bounce = 1; bounce <= t.gi.bounces; ++bounce) {
        data.indirect = previous.data();
        tbb::parallel_for(uint32_t(0), P.depth, [&](uint32_t j) {
            for (uint32_t i = 0; i < P.width; ++i) {
                const glm::vec3 albedo = material_albedo(snap, material, shared::hf_sample_uv(i, j, P.width, P.depth));
                const glm::vec2 g{float(i), float(j)};
                const glm::vec3 n = shared::hf_sample_normal(i, j, data);
                glm::vec3 r;
                if (bounce > 1) {
                    r = albedo * shared::k_inv_pi * shared::hf_irradiance(shared::hf_indirect_at(g, data), n);
                } else {
                    r = albedo * shared::k_inv_pi * shared::hf_irradiance(shared::hf_sky_at(g, data), n) +
                        material.emission;
                    r += shared::hf_bounce_lights(i, j, albedo, 0u, P.light_count, data);
                }
                if (!finite3(r)) r = glm::vec3(0.0f);
                out.radiance[size_t(j) * P.width + i] = glm::vec4(r, 1.0f);
            }
        });
        build_pyramid(out.radiance, P, box_vec4);
        data.radiance = out.radiance.data();
        std::vector<glm::vec3> current(receivers * 9);
        tbb::parallel_for(uint32_t(0), P.rec_d, [&](uint32_t ry) {
            for (uint32_t rx = 0; rx < P.rec_w; ++rx) {
                const shared::HfSh9Rgb v = shared::hf_receiver_indirect(rx, ry, data);
                for (int c = 0; c < 9; ++c) current[(size_t(ry) * P.rec_w + rx) * 9 + c] = v.c[c];
            }
        });
        for (size_t k = 0; k < current.size(); ++k) out.indirect[k] = bounce == 1 ? current[k] : out.indirect[k] + current[k];
        previous = std::move(current);
    }
    return out;
}

HeightfieldCpu cpu_heightfield(const FrameSnapshot& snap, const GBufferImages& g) {
    HeightfieldCpu out;
    out.gi = rt::Image(snap.width, snap.height);
    out.sky = rt::Image(snap.width, snap.height);
    out.indirect = rt::Image(snap.width, snap.height);
    if (snap.terrains.empty() || !snap.terrains[0].gi.enabled) return out;
    for (const TerrainSnapshot& t : snap.terrains) {
        out.terrains.push_back(cpu_heightfield_terrain(snap, t));
        const HeightfieldTerrainCpu& tc = out.terrains.back();
        shared::HfData data;
        data.params = &tc.params;
        data.sky = tc.sky.data();
        data.key = tc.key.data();
        const bool with_key = tc.params.key_azimuths > 0;
        if (with_key && out.key.rgba.empty()) out.key = rt::Image(snap.width, snap.height);
        data.indirect = tc.indirect.data();
        const float id = float(tc.params.instance_id);
        tbb::parallel_for(0, snap.height, [&](int y) {
            for (int x = 0; x < snap.width; ++x) {
                if (g.ids.pixel(x, y)[0] != id) continue;
                const float* p = g.position.pixel(x, y);
                const float* n = g.normal.pixel(x, y);
                const float* a = g.albedo.pixel(x, y);
                const shared::HfPixel px = shared::hf_shade_pixel(glm::vec3(p[0], p[1], p[2]),
                                                                  glm::vec3(n[0], n[1], n[2]),
                                                                  glm::vec3(a[0], a[1], a[2]), data);
                const glm::vec3 gi = px.sky + px.indirect;
                for (int k = 0; k < 3; ++k) {
                    out.gi.pixel(x, y)[k] = gi[k];
                    out.sky.pixel(x, y)[k] = px.sky[k];
                    out.indirect.pixel(x, y)[k] = px.indirect[k];
                }
                out.gi.pixel(x, y)[3] = out.sky.pixel(x, y)[3] = out.indirect.pixel(x, y)[3] = 1.0f;
                if (with_key) {
                    const glm::vec3 k = shared::hf_shade_key(glm::vec3(p[0], p[1], p[2]), glm::vec3(n[0], n[1], n[2]),
                                                             glm::vec3(a[0], a[1], a[2]), data);
                    for (int c = 0; c < 3; ++c) out.key.pixel(x, y)[c] = k[c];
                    out.key.pixel(x, y)[3] = 1.0f;
                }
            }
        });
    }
    return out;
}

}  // namespace render::cpu
