// The CPU mirror of the LGH build (render/lgh/build.h), with TBB: the same levels from the same VPLs, in the
// same storage order (level by level, x fastest), through the same shared math (shaders/shared/lgh.h,
// lgh_fixed.h). It can take the GPU's header as its grid (`grid`), so it is compared with the GPU's build of
// the GPU's own VPLs stage by stage (DESIGN.md §2); in fixed point the raw sums then agree bit for bit.
#pragma once
#include <span>
#include <vector>

#include "render/lgh/params.h"
#include "runtime/error.h"
#include "shared/lgh.h"
#include "shared/lgh_fixed.h"
#include "shared/vpl.h"

namespace render::cpu {

struct CpuLghOptions {
    lgh::Accumulation accumulation = lgh::Accumulation::float32;
    float min_root_size = 1e-3f;
    uint32_t max_levels = 0;      // 0: shared::lgh_level_count(vpls.size()), as a GPU storage sized for them
    uint32_t chunk = 1024;        // the GPU's LghParams::chunk (float mode sums heavy cells chunk by chunk too)
};

struct CpuLghLevel {
    uint32_t level = 0;
    uint32_t res = 0;
    float spacing = 0.0f;
    std::vector<uint32_t> keys;                 // shared::lgh_pack_vertex, ascending in bitmap order
    std::vector<shared::LghSums> sums;          // float32 builds
    std::vector<shared::LghFixed> fixed;        // fixed64 builds
};

struct CpuLgh {
    shared::LghHeader header{};                 // counts and per-level ranges filled as the GPU fills them
    std::vector<CpuLghLevel> levels;            // levels[l - 1] is level l
    std::vector<shared::GridLight> lights;      // all levels, in instance-buffer order
};

// Builds the hierarchy of `vpls` (all slots are read; invalid VPLs are ignored as on the GPU). With `grid`,
// its origin, root size, 1/h_1, level count and fixed-point exponents are used instead of the CPU's own.
rt::Result<CpuLgh> build_lgh_cpu(std::span<const shared::Vpl> vpls, const CpuLghOptions& options,
                                 const shared::LghHeader* grid = nullptr);

// The build's last step, from out.levels' keys and sums (out.header's grid, levels and exponents): the header's
// per-level ranges and vertex/light counts and the grid lights in instance-buffer order. Also used by the dynamic
// update (render/cpu/lgh_update.h).
void finish_lgh_cpu(CpuLgh& out);

}  // namespace render::cpu
