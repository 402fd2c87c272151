#include "render/lgh/params.h"

#include <algorithm>
#include <cmath>

#include "shared/lgh.h"

namespace render::lgh {

const char* to_string(BuildMode m) { return m == BuildMode::gather ? "gather" : "scatter-all"; }
const char* to_string(Accumulation a) { return a == Accumulation::float32 ? "float" : "fixed"; }

float min_root_size_for_scene(float scene_radius) {
    const float r = std::isfinite(scene_radius) ? std::abs(scene_radius) : 0.0f;
    return std::max(1e-3f * r, 1e-6f);
}

rt::Result<LghParams> params_from_settings(const rt::Settings& settings, float scene_radius) {
    LghParams p;
    const std::string build = settings.choice("lgh.build");
    if (build == "gather") p.mode = BuildMode::gather;
    else if (build == "scatter-all") p.mode = BuildMode::scatter_all;
    else return rt::Error::usage(rt::str("setting 'lgh.build' = '", build, "': expected gather or scatter-all"));
    // The dynamic update (lgh.update) works on fixed-point sums only.
    p.accumulation = settings.boolean("lgh.deterministic") || settings.boolean("lgh.update") ? Accumulation::fixed64
                                                                                             : Accumulation::float32;
    p.min_root_size = min_root_size_for_scene(scene_radius);
    return p;
}

BitmapLayout bitmap_layout(uint32_t levels) {
    BitmapLayout b;
    b.levels = std::clamp(levels, 1u, shared::k_lgh_max_levels);
    const uint32_t res1 = shared::lgh_level_res(b.levels, 1);
    b.cell_words = shared::lgh_level_words(res1);
    b.total_words = b.cell_words;
    for (uint32_t l = 1; l <= b.levels; ++l) {
        const uint32_t res = shared::lgh_level_res(b.levels, l);
        b.total_words += shared::lgh_level_words(res);
        b.dense_vertices += uint64_t(res) * res * res;
    }
    return b;
}

LghCapacity estimate_capacity(uint32_t vpls, Accumulation acc, double vertices_per_vpl) {
    LghCapacity c;
    c.vpls = vpls;
    c.max_levels = shared::lgh_level_count(vpls);
    c.accumulation = acc;
    const BitmapLayout b = bitmap_layout(c.max_levels);
    // Surfaces: the occupied cells of a level-1 grid of res^2 x res vertices grow with res^2, not with the VPLs
    // (the synthetic room needs ~11 res^2 vertices over all levels; 24 res^2 leaves a factor 2).
    const double res1 = shared::lgh_level_res(c.max_levels, 1);
    const double surface = 24.0 * res1 * res1;
    const double guess = std::max(1024.0, std::ceil(std::min(vertices_per_vpl * double(vpls), surface)));
    c.vertices = uint32_t(std::min<double>({guess, double(b.dense_vertices), 4.0e9}));
    return c;
}

}  // namespace render::lgh
