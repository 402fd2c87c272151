#include "render/cpu/cpu_lgh_splat.h"

#include <tbb/parallel_for.h>

#include <cmath>
#include <unordered_map>

namespace render::cpu {
namespace {

// One point light of the splat: a grid light, or a raw VPL as a level-0 light.
struct SplatLight {
    glm::vec3 centre, normal, intensity;
    uint32_t level;
};

// The lights of one level bucketed in cubic cells of edge = the level's support: a receiver's lights with B > 0
// lie in the 27 cells around its own.
class LevelIndex {
public:
    LevelIndex(std::vector<SplatLight> lights, float support) : lights_(std::move(lights)), cell_(support) {
        if (!(cell_ > 0.0f)) return;   // unbounded: every light
        for (uint32_t i = 0; i < lights_.size(); ++i) cells_[key(cell_of(lights_[i].centre))].push_back(i);
    }
    template <class Fn>
    void for_each_near(glm::vec3 x, Fn&& fn) const {
        if (!(cell_ > 0.0f)) {
            for (const SplatLight& l : lights_) fn(l);
            return;
        }
        const glm::ivec3 c = cell_of(x);
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    auto it = cells_.find(key(c + glm::ivec3(dx, dy, dz)));
                    if (it == cells_.end()) continue;
                    for (uint32_t i : it->second) fn(lights_[i]);
                }
    }

private:
    glm::ivec3 cell_of(glm::vec3 p) const {
        const glm::vec3 q = glm::floor(p / cell_);
        return glm::ivec3(glm::clamp(q, glm::vec3(-1e6f), glm::vec3(1e6f)));
    }
    static uint64_t key(glm::ivec3 c) {
        auto u = [](int v) { return uint64_t(uint32_t(v + (1 << 20)) & 0x1fffffu); };
        return u(c.x) | (u(c.y) << 21) | (u(c.z) << 42);
    }
    std::vector<SplatLight> lights_;
    float cell_;
    std::unordered_map<uint64_t, std::vector<uint32_t>> cells_;
};

}  // namespace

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
                        std::span<const shared::Vpl> vpls, const shared::SplatParams& params, rt::Image* blended) {
    const int w = g.position.width, h = g.position.height;
    rt::Image out(w, h);
    for (size_t i = 3; i < out.rgba.size(); i += 4) out.rgba[i] = 0.0f;
    if (blended) *blended = out;
    // Lights by level; level 0 = the raw VPLs when drawn.
    std::vector<std::vector<SplatLight>> by_level(shared::k_lgh_max_levels + 1);
    for (const shared::GridLight& l : lights)
        if (l.level >= 1 && l.level <= shared::k_lgh_max_levels)
            by_level[l.level].push_back({l.centre, l.normal, l.intensity, l.level});
    if (params.min_level == 0)
        for (const shared::Vpl& v : vpls) by_level[0].push_back({v.position, v.normal, v.flux, 0u});
    std::vector<LevelIndex> index;
    for (uint32_t l = 0; l < by_level.size(); ++l)
        index.emplace_back(std::move(by_level[l]), shared::lgh_splat_support(params, l));

    tbb::parallel_for(0, h, [&](int y) {
        for (int x = 0; x < w; ++x) {
            const size_t i = (size_t(y) * w + x) * 4;
            if (!(g.position.rgba[i + 3] > 0.0f)) continue;
            const glm::vec3 p(g.position.rgba[i], g.position.rgba[i + 1], g.position.rgba[i + 2]);
            const glm::vec3 n(g.normal.rgba[i], g.normal.rgba[i + 1], g.normal.rgba[i + 2]);
            const glm::vec3 a(g.albedo.rgba[i], g.albedo.rgba[i + 1], g.albedo.rgba[i + 2]);
            glm::vec3 sum(0.0f);
            uint32_t count = 0;
            for (const LevelIndex& li : index)
                li.for_each_near(p, [&](const SplatLight& l) {
                    const glm::vec3 c = shared::lgh_splat_radiance(params, l.level, l.centre, l.normal, l.intensity, p, n, a);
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
