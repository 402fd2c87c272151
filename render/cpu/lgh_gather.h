// The CPU mirror's gather of one upper-level vertex from the level below, shared by the build
// (render/cpu/lgh_build.cpp) and the dynamic update (render/cpu/lgh_update.cpp): the sum over k in {-1, 0, 1}^3
// (z, then y, then x: the GPU's order, shaders/lgh/gather.glsl) of restrict(fine(2V + k), k) over the stored fine
// vertices, in float or in fixed point.
#pragma once
#include <cstdint>

#include "shared/lgh.h"
#include "shared/lgh_fixed.h"

namespace render::cpu {

inline shared::LghSums restrict_sums(const shared::LghSums& s, glm::ivec3 k) { return shared::lgh_restrict(s, k); }
inline shared::LghFixed restrict_sums(const shared::LghFixed& s, glm::ivec3 k) { return shared::lgh_fixed_restrict(s, k); }
inline void add_sums(shared::LghSums& a, const shared::LghSums& b) { shared::lgh_sums_add(a, b); }
inline void add_sums(shared::LghFixed& a, const shared::LghFixed& b) { shared::lgh_fixed_add(a, b); }

// Adds to `acc` the gather of coarse vertex `v` from the fine level of resolution `fres`; `fine(u)` points to the
// stored sums of fine vertex u, or is null when u is not stored. Returns whether any fine vertex was stored.
template <class Acc, class Fine>
bool gather_coarse(glm::uvec3 v, uint32_t fres, const Fine& fine, Acc& acc) {
    const glm::ivec3 v2 = 2 * glm::ivec3(v);
    bool stored = false;
    for (int kz = -1; kz <= 1; ++kz)
        for (int ky = -1; ky <= 1; ++ky)
            for (int kx = -1; kx <= 1; ++kx) {
                const glm::ivec3 k(kx, ky, kz);
                const glm::ivec3 u = v2 + k;
                if (u.x < 0 || u.y < 0 || u.z < 0 || u.x >= int(fres) || u.y >= int(fres) || u.z >= int(fres)) continue;
                const Acc* f = fine(glm::uvec3(u));
                if (!f) continue;
                stored = true;
                add_sums(acc, restrict_sums(*f, k));
            }
    return stored;
}

}  // namespace render::cpu
