// The dispatches of the LGH build passes (build.cpp adds the passes; these record their commands): pipelines,
// the build plan (sort digits, scratch layout, capacities), a small recorder with the barriers and indirect
// dispatches the passes share, and one function per pass. Internal to render/lgh.
#pragma once
#include <vulkan/vulkan_core.h>

#include <cstdint>

#include "render/graph/graph.h"
#include "render/lgh/params.h"
#include "render/lgh/storage.h"
#include "render/passes/pipeline_cache.h"

namespace render::vk {
class Cmd;
class Context;
class Pipeline;
}  // namespace render::vk

namespace render::lgh {

// Indirect dispatch slots (uvec3 each, 64-wide groups): 0..9 the vertices of levels 1..10, 10 all vertices,
// 11 heavy chunks, 12 runs (occupied cells), 13..20 the runs of parity class 0..7.
inline constexpr uint32_t k_args_all_vertices = 10;
inline constexpr uint32_t k_args_heavy_chunks = 11;
inline constexpr uint32_t k_args_runs = 12;
inline constexpr uint32_t k_args_classes = 13;
inline constexpr uint32_t k_args_vertex_scan = 21;   // the scan blocks of hdr.vertices + 1 values
inline constexpr uint64_t k_args_bytes = 512;
inline constexpr uint32_t k_sort_tile = 16384;      // keys per radix-sort workgroup (2048 per lane)
inline constexpr uint32_t k_bounds_per_thread = 32;  // VPLs per invocation of the bounds reduction
inline constexpr uint32_t k_scan_block = 2048;

struct Pipelines {
    const vk::Pipeline *bounds, *params, *keys, *keys_mark, *sort_count, *sort_scatter, *sort_inverse, *records;
    const vk::Pipeline *scan_blocks, *scan_popcount, *scan_add;
    const vk::Pipeline *cells, *dilate, *finalize, *runs, *enumerate;
    const vk::Pipeline *level1_heavy, *level1_chunks, *level1_class, *heavy_args, *gather;
    const vk::Pipeline *emit, *compact, *finalize_lights, *scatter_all;
};
// max_bins: the radix sort's largest digit (sort_max_bins of the device's shared memory).
rt::Result<Pipelines> fetch_pipelines(passes::PipelineCache& cache, Accumulation acc, uint32_t max_bins);
uint32_t sort_max_bins(uint32_t max_compute_shared_bytes);

struct ScratchLayout {
    uint64_t partials = 0, keys_a = 0, vals_a = 0, keys_b = 0, vals_b = 0, counts = 0, counts_scan = 0;
    uint64_t records = 0, run_flags = 0, run_flags_scan = 0, runs = 0, class_first = 0;
    uint64_t heavy = 0, heavy_entry = 0, heavy_map = 0, heavy_partials = 0;
    uint64_t bits_scan = 0, flags = 0, flags_scan = 0;
    uint64_t total = 0;
};

struct Plan {
    uint32_t capacity = 1;        // VPL slots read
    uint32_t vertices = 1;        // storage capacity (vertices)
    uint32_t max_levels = 1;
    uint32_t max_groups_x = 65535;
    uint32_t bounds_groups = 1;
    uint32_t key_bits = 0, sentinel = 1, sort_passes = 1, digit_bits = 1, bins = 2, tiles = 1, max_bins = 256;
    BitmapLayout bitmap;
    uint32_t level_words[10] = {};
    uint32_t heavy_capacity = 0, chunk_capacity = 0;
    bool gather = true;
    bool fixed = false;
    ScratchLayout scratch;
    uint64_t sorted_keys = 0;     // scratch offset of the sorted keys after the last radix pass
    uint64_t dest = 0;            // scratch offset of the inverse permutation the last pass writes
};
Plan make_plan(const LghCapacity& cap, const LghParams& params, uint32_t input_capacity, uint32_t max_groups_x,
               uint32_t max_bins);
ScratchLayout scratch_layout(const LghCapacity& cap, const LghParams& params, uint32_t input_capacity,
                             uint32_t max_bins);
uint64_t scan_scratch_bytes(uint64_t n);

// Binds pipelines with the header at binding 0, pushes constants, dispatches, and separates dispatches with
// one global barrier (compute and transfer writes -> compute, indirect and transfer). It starts with one too:
// the header is read as a uniform buffer, an access the frame graph's storage-read barriers do not cover.
class Recorder {
public:
    Recorder(vk::Context& ctx, vk::Cmd& cmd, VkBuffer header) : ctx_(ctx), cmd_(cmd), header_(header) { barrier(); }
    VkDeviceAddress address(VkBuffer b) const;
    template <class T>
    void use(const vk::Pipeline* p, const T& push) { use_raw(p, &push, sizeof(T)); }
    void linear(uint64_t threads);
    void groups(uint64_t groups);
    void indirect(VkBuffer args, uint32_t slot);
    void barrier();
    void fill(VkBuffer b, VkDeviceSize offset, VkDeviceSize size, uint32_t value);
    void copy(VkBuffer src, VkDeviceSize src_offset, VkBuffer dst, VkDeviceSize dst_offset, VkDeviceSize size);
    // Exclusive prefix sum of n uints (popcounts of bitmap words with `popcount`), src may equal dst; scratch
    // holds scan_scratch_bytes(n). Ends with a barrier.
    void scan(const Pipelines& pl, VkDeviceAddress src, VkDeviceAddress dst, uint64_t n, VkDeviceAddress scratch,
              bool popcount);
    // The same for the first values only: as many blocks as the indirect arguments at `slot` of `args` say
    // (at most n's); the values past them are left as they were.
    void scan_first(const Pipelines& pl, VkDeviceAddress src, VkDeviceAddress dst, uint64_t n, VkDeviceAddress scratch,
                    VkBuffer args, uint32_t slot);

private:
    void use_raw(const vk::Pipeline* p, const void* push, size_t size);
    vk::Context& ctx_;
    vk::Cmd& cmd_;
    VkBuffer header_;
};

struct LghGrid;
// grid: how the header's grid is chosen (nullptr: fitted to the VPLs).
void record_bounds(Recorder& r, const Pipelines& pl, const Plan& plan, VkDeviceAddress vpls, VkDeviceAddress count,
                   VkDeviceAddress scratch, const LghParams& params, const LghGrid* grid = nullptr);
void record_sort(Recorder& r, const Pipelines& pl, const Plan& plan, VkDeviceAddress vpls, VkDeviceAddress scratch);
void record_cells(Recorder& r, const Pipelines& pl, const Plan& plan, VkDeviceAddress vpls, VkBuffer scratch_buffer,
                  VkDeviceAddress scratch, VkDeviceAddress args, VkDeviceAddress bits, VkDeviceAddress ranks,
                  VkDeviceAddress keys, bool gather);
// The layout the keys buffer holds keys of (the dynamic update: its header, bitmap and ranks before the change).
struct KeptLayout {
    VkDeviceAddress header = 0, bits = 0, ranks = 0;
};
// The vertex occupancy of every level dilated from the level-1 cell bits, the ranks, the header's per-level
// ranges and the indirect arguments (finalize), and the vertex keys (enumerate.comp); scan_scratch holds
// scan_scratch_bytes(total_words + 1). Part of record_cells; the dynamic update (update.cpp) lays a changed cell
// occupancy out with it, passing the layout before the change: a bitmap word whose bits and vertex index are the
// same in both keeps its keys. Ends with a barrier.
void record_vertex_layout(Recorder& r, const Pipelines& pl, const Plan& plan, VkDeviceAddress scan_scratch,
                          VkDeviceAddress args, VkDeviceAddress bits, VkDeviceAddress ranks, VkDeviceAddress keys,
                          const KeptLayout& kept = {});
void record_level1(Recorder& r, const Pipelines& pl, const Plan& plan, VkDeviceAddress scratch, VkBuffer args_buffer,
                   VkDeviceAddress args, VkDeviceAddress bits, VkDeviceAddress ranks, VkDeviceAddress keys,
                   VkDeviceAddress sums, uint32_t chunk);
void record_gather(Recorder& r, const Pipelines& pl, VkBuffer args_buffer, uint32_t level, VkDeviceAddress bits,
                   VkDeviceAddress ranks, VkDeviceAddress keys, VkDeviceAddress sums);
void record_scatter_all(Recorder& r, const Pipelines& pl, const Plan& plan, VkDeviceAddress vpls, uint32_t level,
                        VkDeviceAddress bits, VkDeviceAddress ranks, VkDeviceAddress sums);
void record_compact(Recorder& r, const Pipelines& pl, const Plan& plan, VkDeviceAddress scratch, VkBuffer args_buffer,
                    VkDeviceAddress keys, VkDeviceAddress sums, VkDeviceAddress lights);

// The pass `name` that writes the grid lights of every stored vertex (the build's lgh-compact): record_compact over h's keys and sums into h's lights, the scan flags at plan.scratch's
// offsets of `scratch`, the dispatch from `args`. Returns h with the pass's versions.
LghHandles add_compact_pass(graph::FrameGraph& g, const std::string& name, vk::Context& ctx, const Pipelines& pl,
                            const Plan& plan, VkBuffer header, LghHandles h, graph::BufferHandle scratch,
                            graph::BufferHandle args);

}  // namespace render::lgh
