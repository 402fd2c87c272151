// Dynamic update of the LGH on the GPU instead of a rebuild (issue D1; the CPU mirror is render/cpu/lgh_update.h).
// Fixed-point sums only: int64 sums are exact and order-independent, so subtracting the changed VPLs' old
// contributions and adding their new ones gives, bit for bit, what a fresh build of the same VPLs on the same grid
// gathers — after any number of updates (no drift, no periodic rebuild).
//
// The grid is kept across updates: a build for updates uses LghGrid::Mode::update (the VPLs' bounds grown by a
// margin, exponents with room for twice the VPLs and twice the largest flux; shared::lgh_update_header), so small
// motions never move the root cell. Beside the storage an LghUpdateState keeps a VPL count per level-1 cell (dense,
// 4 B x 8^(L-1): 8 MiB at L = 8), from which a cell's occupancy follows exactly, and as much again for the heads
// of the per-cell lists the changed VPLs are grouped in (0 between updates).
//
// One update, as graph passes (none of them reads every VPL):
//   lgh-update-cells     the changed VPLs' cell counts, the cells' occupancy bits, the header's VPL counts; the
//                        status word flags what the update cannot take (below). The changed VPLs linked into a
//                        list per level-1 cell, the touched cells listed by parity class and marked at every level
//                        >= 2 (dirty-cell bitmaps; shaders/lgh/update_links.glsl)
//   lgh-update-layout    vertex occupancy, ranks, per-level ranges and keys laid out again from the cell bits
//                        (the build's dilation and scan, O(bitmap); a bitmap word whose bits and vertex index did
//                        not change keeps its keys)
//   lgh-update-slots     a vanished vertex's slot (render/lgh/storage.h: where its sums and light are) gets an
//                        empty light and goes on the free list (by bitmap word); every vertex of the new layout keeps
//                        its slot or, when new, takes a free one (else the next never handed out) with zero sums
//                        (written into the second slots buffer: 4 B a vertex); the header's light ranges then cover
//                        the slots in use
//   lgh-update-level1    class by class, each touched cell's corners take the sum of its changed VPLs' quantized
//                        contributions (negated when removed): no atomics, no two threads on one vertex; the
//                        thread of the last class around a corner writes its light
//   lgh-update-gather    level by level (2..L), the vertices next to a marked cell gathered again from the
//                        level below (the build's formula), and their lights written: the marked cells' corners,
//                        or every vertex of the level tested when that is fewer threads
//   lgh-update-lights    the first update after a build only: every vertex's light at its slot (the build had
//                        compacted them), O(vertices) once
// Cost: O(changed VPLs) for the deltas and the lights, O(bitmap words) for the layout (a uint per stored vertex
// for its slot); the build's O(VPLs) bounds, sort and level-1 gather and its O(vertices) compaction are what it
// saves. Nothing is moved: a vertex keeps its slot until it vanishes or the next build. A vanished vertex's slot
// holds an empty light (the splat's quad pass skips it) until a new vertex takes it from the free-slot list; a slot
// never handed out is taken only when that list is empty, so the slots handed out never exceed the most vertices
// stored at once since the build (a storage that cannot hold the new layout overflows as before: rebuilt on the same
// grid).
//
// The status word: k_update_outside_root (an added VPL left the root cube), k_update_unknown_removal (a removed VPL
// whose cell held none: the removals were not VPLs of the hierarchy), k_update_grid_refused (the valid count calls
// for another level count — more levels, or two fewer — or the count or an added flux exceeds the exponents'
// headroom); any of them, or a vertex overflow of the storage, means the result is void: rebuild (GpuLghUpdater
// does, and reports why). k_update_layout_changed (a cell became occupied or empty) is information only.
#pragma once
#include <string>
#include <vector>

#include "render/graph/vulkan_backend.h"
#include "render/lgh/build.h"
#include "render/vk/buffer.h"

namespace render::lgh {

inline constexpr uint32_t k_update_outside_root = 1;
inline constexpr uint32_t k_update_unknown_removal = 2;
inline constexpr uint32_t k_update_layout_changed = 4;
inline constexpr uint32_t k_update_grid_refused = 8;
// Why a status word voids an update ("" when it does not).
std::string update_refusal(uint32_t status);

// The capacity a storage for updates is reserved with: `cap` with 1.5 x the vertices its hierarchy needs (room for
// the vertices updates add, where LghStorage::fit leaves 10 %).
LghCapacity update_capacity(const LghCapacity& cap, uint32_t required_vertices);
// After a build for updates: whether its storage must be reserved again with update_capacity (the build overflowed,
// or the storage holds over twice that: the update's layout and compaction cost per vertex of capacity).
bool update_refit_needed(const LghCapacity& cap, const shared::LghHeader& built);

// The update's persistent buffers beside an LghStorage: the per-cell VPL counts, the per-cell list heads of the
// changed VPLs (shaders/lgh/update_links.glsl; 0 between updates), the status buffer (the flags, the vertex
// slots handed out and the free ones: shaders/lgh/update_status.glsl), the free-slot list and a second slots
// buffer of the storage's size (the update writes the new layout's slots there; swap_slots_with() then exchanges it
// with the storage's).
class LghUpdateState {
public:
    // Sized for the storage's capacity: most levels (8^(max_levels - 1) cells) and vertices.
    rt::Status reserve(vk::Context& ctx, const LghCapacity& capacity);
    uint64_t bytes() const {
        return counts_.size() + heads_.size() + status_.size() + spare_.size() + free_.size();
    }
    uint64_t spare_bytes() const { return spare_.size(); }
    struct Handles {
        graph::BufferHandle counts, heads, status, spare, free;
    };
    Handles import_into(graph::FrameGraph& graph, bool with_spare);
    void end_frame(const graph::FrameGraph& graph);
    // After an update's frame executed (and end_frame): the storage takes the new slots, this keeps the old buffer.
    void swap_slots_with(LghStorage& storage);
    // After a frame (waited for).
    rt::Result<uint32_t> read_status(vk::Context& ctx) const;
    rt::Result<std::vector<uint32_t>> read_counts(vk::Context& ctx) const;

    // The grid the storage's hierarchy was built on for updates (LghGrid::Mode::update) and its headroom:
    // shared::lgh_update_max_valid(valid) VPLs of flux up to 2 x the largest flux of that build. add_lgh_update
    // needs one; clear_grid() after a build on another grid.
    void set_grid(const shared::LghHeader& built);
    void clear_grid() { has_grid_ = false; }
    bool has_grid() const { return has_grid_; }
    uint32_t max_valid() const { return max_valid_; }
    float max_flux() const { return max_flux_; }

private:
    bool has_grid_ = false;
    uint32_t max_valid_ = 0;
    float max_flux_ = 0.0f;
    vk::Buffer counts_, heads_, status_, spare_, free_;
    uint32_t max_levels_ = 0;
    graph::ResourceState states_[3], spare_state_, free_state_;
    Handles handles_;
};

// Changed VPLs: shared::Vpl[count] at `offset` bytes of `vpls` (valid or not; invalid ones are skipped as the
// build skips them).
struct LghChange {
    graph::BufferHandle vpls;
    VkDeviceSize offset = 0;
    uint32_t count = 0;
};

struct LghUpdateInput {
    LghChange removed, added;   // removed: VPLs of the hierarchy as they were added; a moved VPL is one of each
    uint32_t vpl_count = 0;     // VPL slots read after the change, valid or not (the header's vpl_count) ...
    graph::BufferHandle count;  // ... or, when valid, min(the uint at count_offset, count_capacity) (the GPU's count
    VkDeviceSize count_offset = 0;   // word of the VPL buffer a rebuild would read)
    uint32_t count_capacity = 0;
    // added[i] replaces removed[i] (equal counts): a regenerated slot, a moved or re-coloured VPL. A pair within one
    // level-1 cell then costs one difference per corner instead of a removal and an addition.
    bool paired = false;
};

// Adds the update passes (above: lgh-update-cells, -layout, -slots, -level1, -gather, and -lights after a build) for a storage built with
// LghGrid::Mode::update and its state (reserved for the storage's capacity, its grid set: LghUpdateState::set_grid).
// After the frame: storage.end_frame(graph, false), state.end_frame(graph), state.swap_slots_with(storage). Errors:
// float sums, a storage not built or not on an update grid, an input buffer handle invalid.
rt::Result<LghHandles> add_lgh_update(graph::FrameGraph& graph, const LghEnv& env, const LghUpdateInput& input,
                                      LghStorage& storage, LghUpdateState& state, const LghParams& params);

// After add_lgh_build in the same graph (for updates): the per-cell counts of input's VPLs (pass lgh-update-counts).
rt::Status add_lgh_update_counts(graph::FrameGraph& graph, const LghEnv& env, const LghInput& input,
                                 const LghStorage& storage, const LghHandles& built, LghUpdateState& state);

// What one build or update did.
struct LghUpdateRun {
    shared::LghHeader header{};
    bool rebuilt = false;        // update(): it rebuilt instead (reason says why)
    std::string reason;
    uint32_t status = 0;         // the update's status word (k_update_*)
    std::vector<graph::PassTiming> timings;   // the executed passes (a rebuild: the update's, then the build's)
};

// The GPU update outside a renderer's frame (tests, benchmarks; render/lgh/runner.h's counterpart): owns the
// storage and state, executes one graph per call and reads the header and status back. update() rebuilds on a new
// update grid of `all` when the status voids the update, and on the same grid when only the storage overflowed
// (grown to 1.5 x the vertices needed first). The storage keeps the build's first capacity estimate unless it
// overflows (no shrinking refit: the room is for the vertices updates add).
class GpuLghUpdater {
public:
    GpuLghUpdater(vk::Context& ctx, passes::PipelineCache& pipelines, float margin = 0.25f)
        : ctx_(ctx), pipelines_(pipelines), backend_(ctx), margin_(margin) {}

    // Builds the hierarchy of vpls[0..min(count word, capacity)) on the update grid.
    rt::Result<LghUpdateRun> build(const vk::Buffer& vpls, const vk::Buffer& count, uint32_t capacity);
    // removed/added: shared::Vpl[n] buffers (paired: added[i] replaces removed[i], LghUpdateInput::paired);
    // all/all_count/all_capacity: the VPL set after the change.
    rt::Result<LghUpdateRun> update(const vk::Buffer& removed, uint32_t n_removed, const vk::Buffer& added,
                                    uint32_t n_added, const vk::Buffer& all, const vk::Buffer& all_count,
                                    uint32_t all_capacity, bool paired = false);

    LghStorage& storage() { return storage_; }
    const LghUpdateState& state() const { return state_; }
    const shared::LghHeader& header() const { return header_; }
    const LghParams& params() const { return params_; }

private:
    rt::Result<LghUpdateRun> build_once(const vk::Buffer& vpls, const vk::Buffer& count, uint32_t capacity,
                                        const LghGrid& grid);
    // A build on `grid` (update: a new grid and headroom; given: the grid kept), the storage grown to 1.5 x the
    // vertices it needed when it overflowed.
    rt::Result<LghUpdateRun> build_on(const vk::Buffer& vpls, const vk::Buffer& count, uint32_t capacity,
                                      const LghGrid& grid);
    // Reserves the storage (and the state) with update_capacity for `required_vertices`.
    rt::Status grow(uint32_t required_vertices);
    vk::Context& ctx_;
    passes::PipelineCache& pipelines_;
    graph::VulkanBackend backend_;
    float margin_;
    LghParams params_{BuildMode::gather, Accumulation::fixed64};
    LghStorage storage_;
    LghUpdateState state_;
    shared::LghHeader header_{};
};

}  // namespace render::lgh
