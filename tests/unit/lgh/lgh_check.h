// Shared checks of the LGH tests: a built hierarchy on the GPU (downloaded) and its invariants, and the
// comparison of two hierarchies (GPU vs CPU mirror, gather vs scatter-all, build vs build).
#pragma once
#include <random>
#include <string>
#include <vector>

#include "render/cpu/lgh_build.h"
#include "render/lgh/runner.h"
#include "render/passes/pipeline_cache.h"
#include "shared/lgh.h"
#include "shared/lgh_fixed.h"

namespace lgh_test {

// What a GPU build left in its storage, downloaded.
struct Built {
    shared::LghHeader header{};
    std::vector<shared::GridLight> lights;
    std::vector<uint32_t> keys;
    std::vector<shared::LghSums> sums;     // float builds
    std::vector<shared::LghFixed> fixed;   // fixed builds
    render::lgh::LghRun run;
};

// Uploads `vpls` (count word = vpls.size() unless given, capacity = max(size, capacity)), builds on `grid` and
// downloads.
rt::Result<Built> build_gpu(render::vk::Context& ctx, const std::vector<shared::Vpl>& vpls,
                            const render::lgh::LghParams& params, uint32_t capacity = 0, int64_t count = -1,
                            const render::lgh::LghGrid& grid = {});
// What `storage` holds after a frame with header `h`, downloaded (b.run left empty).
rt::Result<Built> download(render::vk::Context& ctx, const render::lgh::LghStorage& storage, const shared::LghHeader& h);

// The CPU mirror of the same VPLs with the GPU's grid.
rt::Result<render::cpu::CpuLgh> build_cpu(const std::vector<shared::Vpl>& vpls, const render::lgh::LghParams& params,
                                          const shared::LghHeader* grid, uint32_t count);

// Invariants of a built hierarchy (empty string: all hold): per-level energy |sum I_l - sum flux| <= 1e-4 sum
// flux, every centre in the closed support of its vertex, finite spreads in [0, h], normals of length <= 1,
// per-level ranges consistent with the instance buffer.
std::string check_invariants(const std::vector<shared::Vpl>& vpls, uint32_t count, const shared::LghHeader& h,
                             const std::vector<shared::GridLight>& lights, const std::vector<uint32_t>& keys);

// GPU vs CPU: same levels, same vertex keys, raw sums within `rel` of each vertex's own scale (bitwise for
// fixed point when rel == 0), grid lights within `rel` (centre and spread^2 relative to h and h^2).
std::string compare(const Built& gpu, const render::cpu::CpuLgh& cpu, double rel);
// The headers' levels, counts and per-level ranges ("" when equal).
std::string compare_headers(const shared::LghHeader& a, const shared::LghHeader& b);
// Two GPU builds.
std::string compare(const Built& a, const Built& b, double rel);

// A random VPL in the box [lo, hi] (flux log-uniform in [flux_lo, flux_hi], coloured).
shared::Vpl make_vpl(std::mt19937& rng, glm::vec3 lo, glm::vec3 hi, float flux_lo = 0.1f, float flux_hi = 2.0f,
                     uint32_t slot = 0);
// One random change of `vpls` (the dynamic-update tests, issue D1): a coherent group (the VPLs of one emitter)
// moved by a small offset, scattered VPLs moved, some removed, 60 added, or the fluxes of one emitter's VPLs
// scaled by [0.5, 1]. Returns what was removed and added; `vpls` becomes the set after the change.
void random_change(std::mt19937& rng, std::vector<shared::Vpl>& vpls, std::vector<shared::Vpl>& removed,
                   std::vector<shared::Vpl>& added, glm::vec3 lo, glm::vec3 hi, uint32_t emitters);

}  // namespace lgh_test
