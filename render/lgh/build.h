// The LGH build as frame-graph passes (DESIGN.md §7). Gather mode (the default):
//   lgh-bounds      VPL bounding box and largest flux (GPU reduction), then the header: L from the count,
//                   H = 1.1 x largest extent (>= params.min_root_size), spacings, bitmap layout
//   lgh-sort        level-1 cell key per VPL, stable LSD radix sort, VPLs prepared in cell order
//   lgh-cells       occupancy bitmap of the level-1 cells, of every level's vertices (dilation, no atomics),
//                   ranks (prefix popcount), per-level vertex ranges, cell runs, vertex keys
//   lgh-level1      raw sums of every level-1 vertex gathered from its 8 cells' VPLs, one parity class of cells
//                   after the other (heavy cells in chunks; a vertex's first class stores, later ones add)
//   lgh-gather-<l>  raw sums of level l >= 2 gathered from level l-1 (27 neighbours, no atomics)
//   lgh-compact     non-empty vertices of all levels -> one GridLight instance buffer, per-level offsets
// Scatter-all mode (`lgh.build=scatter-all`, the baseline) replaces lgh-sort/lgh-level1/lgh-gather-<l> by
//   lgh-scatter-all-<l>  every VPL into the 8 corners of its level-l cell with native float (int64) atomics
// into the same storage (lgh-cells then marks the cells with one atomic per VPL instead of from the sort).
// Every pass's loops are bounded per invocation (llvmpipe ends loops after 65,535 iterations).
#pragma once
#include <string>
#include <vector>

#include "render/graph/backend.h"
#include "render/lgh/params.h"
#include "render/lgh/storage.h"
#include "render/passes/pipeline_cache.h"

namespace render::passes {
struct PassEnv;
}

namespace render::lgh {

struct LghEnv {
    vk::Context& ctx;
    passes::PipelineCache& pipelines;
};

// The grid a build lays over its VPLs. fit: the root cube of their bounds, L and exponents from their count
// and flux (shared::lgh_init_header). update: the grid a dynamic update keeps (shared::lgh_update_header; bounds
// grown by `margin`, exponent headroom; fixed point only). given: the root cube of given.bounds_lo/hi with
// given.levels levels (at most the storage's) and given's exponents and largest flux — a fresh build on the grid of
// an earlier (e.g. updated) hierarchy, to compare with it.
struct LghGrid {
    enum class Mode { fit, update, given };
    Mode mode = Mode::fit;
    float margin = 0.25f;
    shared::LghHeader given{};
};

// The VPLs (L1's output): shared::Vpl[capacity] at vpl_offset bytes of `vpls`, and a uint count word at
// count_offset bytes of `count` (which may be the same buffer). Only the first min(count, capacity) slots are
// read; VPLs with a non-finite position or a non-finite or negative flux are ignored (header.invalid_vpls).
struct LghInput {
    graph::BufferHandle vpls;
    VkDeviceSize vpl_offset = 0;
    graph::BufferHandle count;
    VkDeviceSize count_offset = 0;
    uint32_t capacity = 0;
    // Prefix of the build's pass names ("lgh-bounds" -> "<prefix>lgh-bounds"): a second hierarchy in the same
    // frame (the many-light one, render/passes/many_lights.h) uses "many-". Its resources take the storage's
    // name prefix (LghStorage::set_name_prefix).
    std::string pass_prefix;
    LghGrid grid;
};

// Adds the build passes; they write the persistent storage (imported). The header is exported so the host
// can read it after the frame (LghStorage::read_header, lgh_stats). Call storage.end_frame(graph, true) after
// the frame executed. Errors: input capacity over the storage's, accumulation mismatch, a missing pipeline.
rt::Result<LghHandles> add_lgh_build(graph::FrameGraph& graph, const LghEnv& env, const LghInput& input,
                                     LghStorage& storage, const LghParams& params);
rt::Result<LghHandles> add_lgh_build(graph::FrameGraph& graph, passes::PassEnv& env, const LghInput& input,
                                     LghStorage& storage, const LghParams& params);

// Last frame's LGH, imported unchanged (the VPLs did not change): no passes. Call
// storage.end_frame(graph, false) after the frame.
LghHandles import_lgh(graph::FrameGraph& graph, LghStorage& storage);

// Transient bytes a build allocates in the graph (scratch and indirect arguments) on a device with
// `max_compute_shared_bytes` of shared memory (it sets the radix sort's digit width).
uint64_t lgh_scratch_bytes(const LghCapacity& capacity, const LghParams& params, uint32_t input_capacity,
                           uint32_t max_compute_shared_bytes = 32768);

// The names of the passes a build adds for a storage of `max_levels` levels (for the stats).
std::vector<std::string> lgh_pass_names(BuildMode mode, uint32_t max_levels, const std::string& prefix = "");

}  // namespace render::lgh
