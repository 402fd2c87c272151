#include "render/cpu/cpu_lgh_splat.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "render/cpu/lgh_light_index.h"

namespace render::cpu {
namespace {

// One point light of the splat: a grid light, or a raw VPL as a level-0 light.
struct SplatLight {
    glm::vec3 centre, normal, normal_abs, intensity;
    uint32_t level;
    uint32_t tile;
};

}  // namespace

std::vector<uint32_t> interleave_light_tiles(std::span<const shared::GridLight> lights, uint32_t n) {
    std::vector<uint32_t> tiles(lights.size(), 0);
    std::vector<uint32_t> rank(shared::k_lgh_max_levels + 2, 0);
    for (size_t i = 0; i < lights.size(); ++i) {
        const uint32_t l = std::min<uint32_t>(lights[i].level, shared::k_lgh_max_levels + 1);
        tiles[i] = shared::interleave_light_tile(n, rank[l]++);
    }
    return tiles;
}

shared::SplatParams splat_params(const shared::LghHeader& header, float alpha, uint32_t min_level, float eps) {
    shared::SplatParams p{};
    p.alpha = alpha;
    p.h1 = header.level[0].spacing;
    p.eps2 = eps * eps;
    p.min_level = min_level;
    p.top_level = header.levels;
    return p;
}

rt::Image cpu_lgh_splat(const GBufferImages& g, std::span<const shared::GridLight> lights,
                        std::span<const shared::Vpl> vpls, const shared::SplatParams& params, rt::Image* blended,
                        const shared::InterleaveLayout* interleave) {
    const int w = g.position.width, h = g.position.height;
    const uint32_t n = interleave ? interleave->n : 1u;
    const float scale = shared::interleave_scale(n);
    const std::vector<uint32_t> light_tiles = interleave_light_tiles(lights, n);
    rt::Image out(w, h);
    for (size_t i = 3; i < out.rgba.size(); i += 4) out.rgba[i] = 0.0f;
    if (blended) *blended = out;
    // Lights by level; level 0 = the raw VPLs when drawn.
    std::vector<std::vector<SplatLight>> by_level(shared::k_lgh_max_levels + 1);
    for (size_t i = 0; i < lights.size(); ++i) {
        const shared::GridLight& l = lights[i];
        if (l.level >= 1 && l.level <= shared::k_lgh_max_levels)
            by_level[l.level].push_back(
                {l.centre, l.normal, l.normal_abs, l.intensity * scale, l.level, light_tiles[i]});
    }
    if (params.min_level == 0)
        for (size_t i = 0; i < vpls.size(); ++i)
            by_level[0].push_back({vpls[i].position, vpls[i].normal, glm::abs(vpls[i].normal),
                                   vpls[i].flux * scale, 0u, shared::interleave_light_tile(n, uint32_t(i))});
    std::vector<SplatLight> all;
    std::vector<LghLightIndex> index;
    for (uint32_t l = 0; l < by_level.size(); ++l) {
        std::vector<glm::vec3> centres;
        std::vector<uint32_t> ids;
        for (const SplatLight& sl : by_level[l]) {
            centres.push_back(sl.centre);
            ids.push_back(uint32_t(all.size()));
            all.push_back(sl);
        }
        index.emplace_back(std::move(centres), std::move(ids), shared::lgh_splat_support(params, l));
    }

    tbb::parallel_for(0, h, [&](int y) {
        for (int x = 0; x < w; ++x) {
            const size_t i = (size_t(y) * w + x) * 4;
            if (!(g.position.rgba[i + 3] > 0.0f)) continue;
            const glm::vec3 p(g.position.rgba[i], g.position.rgba[i + 1], g.position.rgba[i + 2]);
            const glm::vec3 n(g.normal.rgba[i], g.normal.rgba[i + 1], g.normal.rgba[i + 2]);
            const glm::vec3 a(g.albedo.rgba[i], g.albedo.rgba[i + 1], g.albedo.rgba[i + 2]);
            glm::vec3 sum(0.0f);
            uint32_t count = 0;
            const uint32_t tile = interleave ? shared::interleave_pixel_tile(*interleave, glm::uvec2(x, y)) : 0u;
            for (const LghLightIndex& li : index)
                li.for_each_near(p, [&](uint32_t id) {
                    const SplatLight& l = all[id];
                    if (l.tile != tile) return;
                    const glm::vec3 c =
                        shared::lgh_splat_radiance(params, l.level, l.centre, l.normal, l.normal_abs, l.intensity, p, n, a);
                    sum += c;
                    count += c.x + c.y + c.z > 0.0f ? 1u : 0u;
                });
            if (blended) blended->rgba[i] = float(count);
            out.rgba[i + 0] = sum.x;
            out.rgba[i + 1] = sum.y;
            out.rgba[i + 2] = sum.z;
        }
    });
    return out;
}

}  // namespace render::cpu
