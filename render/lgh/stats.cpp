#include "render/lgh/stats.h"

#include <algorithm>

namespace render::lgh {

LghStats lgh_stats(const shared::LghHeader& h, const std::vector<graph::PassTiming>& timings, bool rebuilt,
                   uint64_t storage_bytes) {
    LghStats s;
    s.rebuilt = rebuilt;
    s.levels = h.levels;
    s.vpls = h.vpl_count;
    s.valid_vpls = h.valid_vpls;
    s.invalid_vpls = h.invalid_vpls;
    s.cells = h.cells;
    s.vertices = h.vertices;
    s.lights = h.lights;
    s.heavy_cells = h.heavy_vertices;
    s.overflow = h.overflow != 0;
    s.root_size = h.root_size;
    s.storage_bytes = storage_bytes;
    if (rebuilt)
        for (const graph::PassTiming& t : timings)
            if (t.name.rfind("lgh-", 0) == 0 && t.name != "lgh-stream") {
                s.passes.push_back(t);
                s.build_ms += t.gpu_ms;
            }
    for (uint32_t l = 1; l <= std::min(h.levels, shared::k_lgh_max_levels); ++l) {
        LghLevelStats ls;
        ls.level = l;
        ls.lights = h.level[l - 1].light_count;
        ls.vertices = h.level[l - 1].count;
        ls.spacing = h.level[l - 1].spacing;
        const std::string names[3] = {l == 1 ? "lgh-level1" : "lgh-gather-" + std::to_string(l),
                                      "lgh-scatter-all-" + std::to_string(l), ""};
        for (const graph::PassTiming& t : s.passes)
            if (t.name == names[0] || t.name == names[1]) ls.build_ms += t.gpu_ms;
        s.per_level.push_back(ls);
    }
    return s;
}

void LghStats::add_counters(std::map<std::string, double>& c) const {
    c["lgh.rebuilt"] = rebuilt ? 1 : 0;
    c["lgh.levels"] = levels;
    c["lgh.vpls"] = valid_vpls;
    c["lgh.invalid_vpls"] = invalid_vpls;
    c["lgh.cells"] = cells;
    c["lgh.vertices"] = vertices;
    c["lgh.lights"] = lights;
    c["lgh.heavy_cells"] = heavy_cells;
    c["lgh.overflow"] = overflow ? 1 : 0;
    c["lgh.build_ms"] = build_ms;
    c["lgh.storage_bytes"] = double(storage_bytes);
    for (const LghLevelStats& l : per_level) {
        const std::string p = "lgh.level" + std::to_string(l.level) + ".";
        c[p + "lights"] = l.lights;
        c[p + "vertices"] = l.vertices;
        c[p + "spacing"] = l.spacing;
        c[p + "build_ms"] = l.build_ms;
    }
}

}  // namespace render::lgh
