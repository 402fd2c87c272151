#include "render/passes/heightfield_params.h"

#include <algorithm>

#include "shared/heightfield_tables.h"

namespace render::passes {

shared::HfParams heightfield_params(const FrameSnapshot& snap, const TerrainSnapshot& t) {
    shared::HfParams p{};
    p.frame = t.frame;
    p.inv_frame = t.inv_frame;
    shared::HfShRgb env;
    for (int i = 0; i < 16; ++i) p.env_sh[i] = env.c[i] = t.environment_sh[size_t(i)];
    shared::hf_sh_product_matrix(env, p.sky_matrix);
    p.width = uint32_t(t.width);
    p.depth = uint32_t(t.depth);
    const uint32_t n = std::max(p.width, p.depth);
    p.levels = 1;
    while (p.levels < shared::k_hf_max_levels && shared::hf_level_size(n, p.levels - 1) > 1) ++p.levels;
    uint32_t offset = 0;
    for (uint32_t l = 0; l < shared::k_hf_max_levels; ++l) {
        p.level_w[l] = l < p.levels ? shared::hf_level_size(p.width, l) : 0u;
        p.level_d[l] = l < p.levels ? shared::hf_level_size(p.depth, l) : 0u;
        p.level_offset[l] = offset;
        offset += p.level_w[l] * p.level_d[l];
    }
    p.azimuths = std::clamp(t.gi.azimuths, 1u, shared::k_hf_max_azimuths);
    p.samples_per_level = std::clamp(t.gi.samples_per_level, 1u, shared::k_hf_max_samples_per_level);
    p.subsample = std::max(t.gi.subsample, 1u);
    p.rec_w = (p.width + p.subsample - 1) / p.subsample;
    p.rec_d = (p.depth + p.subsample - 1) / p.subsample;
    p.cell = t.cell;
    p.phi0 = 0.0f;
    p.instance_id = t.instance + 1;
    p.material = t.material;
    p.level_bias = shared::hf_level_bias(p.samples_per_level);
    p.max_samples = std::min(shared::hf_max_samples(n, p.samples_per_level),
                             shared::k_hf_max_march_steps / p.azimuths);
    p.light_count = uint32_t(snap.lights.size());
    // The key light's restricted swath (option): the first directional light, azimuths key_delta apart.
    p.key_azimuths = 0;
    p.key_dir = glm::vec3(0.0f, 1.0f, 0.0f);
    p.key_delta = std::clamp(t.gi.key_delta, 0.01f, 1.5f);
    for (const shared::GpuLight& l : snap.lights)
        if (l.kind == shared::k_light_directional && t.gi.key_azimuths > 0) {
            p.key_azimuths = std::min(t.gi.key_azimuths, shared::k_hf_max_azimuths);
            p.key_dir = glm::normalize(glm::mat3(t.inv_frame) * -l.direction);
            // A distant light of irradiance E from ω_l: radiance SH E·Y_i(ω_l).
            const shared::HfSh y = shared::hf_sh_eval(shared::hf_sh_axes(p.key_dir));
            shared::HfShRgb b;
            for (int i = 0; i < 16; ++i) b.c[i] = l.color * y.c[i];
            shared::hf_sh_product_matrix(b, p.key_matrix);
            break;
        }
    return p;
}

size_t heightfield_pyramid_entries(const shared::HfParams& p) {
    return size_t(p.level_offset[p.levels - 1]) + size_t(p.level_w[p.levels - 1]) * p.level_d[p.levels - 1];
}

size_t heightfield_memory_bytes(const shared::HfParams& p, uint32_t bounces) {
    const size_t entries = heightfield_pyramid_entries(p), receivers = heightfield_receivers(p);
    size_t n = sizeof(shared::HfParams) + size_t(p.width) * p.depth * sizeof(float) + entries * sizeof(float) +
               entries * 4 * sizeof(float) + 2 * receivers * 27 * sizeof(float);
    if (bounces >= 2) n += 2 * receivers * 27 * sizeof(float);
    if (p.key_azimuths > 0) n += receivers * 27 * sizeof(float);
    return n;
}

uint32_t heightfield_lights_per_dispatch(const shared::HfParams& p) {
    const uint32_t per_light = shared::k_hf_area_samples * std::max(p.max_samples, 1u);
    return std::clamp(60000u / per_light, 1u, 256u);
}

}  // namespace render::passes
