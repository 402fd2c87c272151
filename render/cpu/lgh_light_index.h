// The CPU mirror's range query over one LGH level (used by the splat and the shadow-sample selection): the level's
// lights bucketed in cubic cells whose edge is the level's support, so a receiver's lights with B > 0 lie in the
// 27 cells around its own; an unbounded support (the top level) lists every light.
#pragma once
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <glm/glm.hpp>

namespace render::cpu {

class LghLightIndex {
public:
    // `centres[i]` of the lights `ids[i]`; support <= 0: unbounded.
    LghLightIndex(std::vector<glm::vec3> centres, std::vector<uint32_t> ids, float support)
        : centres_(std::move(centres)), ids_(std::move(ids)), cell_(support) {
        if (!(cell_ > 0.0f)) return;
        for (uint32_t i = 0; i < centres_.size(); ++i) cells_[key(cell_of(centres_[i]))].push_back(i);
    }

    // fn(id) for every light that may reach x.
    template <class Fn>
    void for_each_near(glm::vec3 x, Fn&& fn) const {
        if (!(cell_ > 0.0f)) {
            for (uint32_t id : ids_) fn(id);
            return;
        }
        const glm::ivec3 c = cell_of(x);
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    auto it = cells_.find(key(c + glm::ivec3(dx, dy, dz)));
                    if (it == cells_.end()) continue;
                    for (uint32_t i : it->second) fn(ids_[i]);
                }
    }

private:
    glm::ivec3 cell_of(glm::vec3 p) const {
        return glm::ivec3(glm::clamp(glm::floor(p / cell_), glm::vec3(-1e6f), glm::vec3(1e6f)));
    }
    static uint64_t key(glm::ivec3 c) {
        auto u = [](int v) { return uint64_t(uint32_t(v + (1 << 20)) & 0x1fffffu); };
        return u(c.x) | (u(c.y) << 21) | (u(c.z) << 42);
    }
    std::vector<glm::vec3> centres_;
    std::vector<uint32_t> ids_;
    float cell_;
    std::unordered_map<uint64_t, std::vector<uint32_t>> cells_;
};

}  // namespace render::cpu
