// What a frame reports about its LGH (`gridlight render --stats`, DESIGN.md §11): per level the grid lights,
// stored vertices and spacing; the build's passes and their times (from the frame graph's pass timings);
// memory. The renderer reads the header after the frame (LghStorage::read_header) and passes its timings.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "render/graph/backend.h"
#include "render/lgh/storage.h"

namespace render::lgh {

struct LghLevelStats {
    uint32_t level = 0;
    uint32_t lights = 0;      // grid lights (non-empty vertices)
    uint32_t vertices = 0;    // stored vertices
    float spacing = 0.0f;     // h_l
    double build_ms = 0.0;    // the pass that built this level (lgh-level1 / lgh-gather-l / lgh-scatter-all-l)
};

struct LghStats {
    bool rebuilt = false;            // built this frame (false: imported)
    uint32_t levels = 0;
    uint32_t vpls = 0, valid_vpls = 0, invalid_vpls = 0;
    uint32_t cells = 0, vertices = 0, lights = 0, heavy_cells = 0;
    bool overflow = false;           // the storage was too small (LghStorage::fit grows it)
    float root_size = 0.0f;
    std::vector<LghLevelStats> per_level;
    std::vector<graph::PassTiming> passes;   // the build's passes, in execution order
    double build_ms = 0.0;                   // sum over them
    uint64_t storage_bytes = 0;

    // Flat counters ("lgh.levels", "lgh.lights", "lgh.level3.lights", "lgh.level3.spacing", "lgh.build_ms", ...).
    void add_counters(std::map<std::string, double>& counters) const;
};

// From the header a build (or the last one, for an imported LGH) left and the frame's pass timings.
LghStats lgh_stats(const shared::LghHeader& header, const std::vector<graph::PassTiming>& timings, bool rebuilt,
                   uint64_t storage_bytes = 0);

}  // namespace render::lgh
