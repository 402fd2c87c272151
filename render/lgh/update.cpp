#include "render/lgh/update.h"

#include <algorithm>
#include <cstddef>

#include "render/lgh/gpu_steps.h"
#include "render/lgh/runner.h"
#include "render/passes/pass_env.h"
#include "render/vk/context.h"
#include "shared/vpl.h"

namespace render::lgh {

using graph::Access;
using graph::BufferHandle;

namespace {

uint64_t align256(uint64_t x) { return (x + 255) & ~uint64_t(255); }
// The counters of shaders/lgh/update_group.comp: per class lengths, first entries, cursors (8 each), the touched
// cells, then the marked cells of levels 2..10.
constexpr uint64_t k_class_words = 25 + 9;
constexpr uint64_t k_dirty_len_word = 25;
// lgh-update-gather's indirect arguments: per level 2..10, by marked cells and by stored vertices.
constexpr uint32_t k_gather_args = 2 * 9;
// The status buffer (shaders/lgh/update_status.glsl): flags and 3 words cleared by each update, then the slots
// handed out and the free slots listed.
constexpr uint64_t k_status_cleared_bytes = 16;
constexpr uint64_t k_status_slots_used_offset = 16;
constexpr uint64_t k_status_free_offset = 20;
constexpr uint64_t k_status_bytes = 32;

struct CellsPush {
    uint64_t removed, added, counts, bits, state;
    uint32_t n_removed, n_added, vpl_count, max_valid;
    float max_flux;
    uint32_t max_levels, paired;
    uint64_t count_word;
    uint32_t count_capacity;
};
struct SlotsPush {
    uint64_t old_header, old_bits, old_ranks, old_slots, bits, keys, slots, sums, lights, status, free_slots;
    uint32_t capacity, first;
};
struct LightRangesPush {
    uint64_t status;
    uint32_t capacity;
};
struct LightsPush {
    uint64_t keys, slots, sums, lights;
};
struct GroupPush {
    uint64_t removed, added, heads, next, class_len, touched, class_cells, dirty, dirty_cells, args;
    uint32_t n_removed, n_added, paired, capacity, max_groups_x, max_levels;
};
struct Level1Push {
    uint64_t removed, added, bits, ranks, sums, slots, lights, heads, next, class_len, class_cells, touched;
    uint32_t n_removed, cls;
};
struct GatherDirtyPush {
    uint64_t bits, ranks, keys, sums, slots, lights, dirty, dirty_len, dirty_cells;
    uint32_t capacity, max_levels, level;
};

struct UpdatePipelines {
    const vk::Pipeline* cells[4];
    const vk::Pipeline *group[5], *level1[2], *gather[2];   // gather[1]: by marked cells
    const vk::Pipeline *slots[2], *light_ranges, *lights;
};

// The pipelines of `shader` with spec constant 0 = 0..n-1.
rt::Status fetch_modes(passes::PipelineCache& c, const char* shader, uint32_t n, const vk::Pipeline** out) {
    for (uint32_t m = 0; m < n; ++m) {
        vk::ComputePipelineDesc d{shader};
        d.spec.set(0, m);
        GL_TRY_ASSIGN(out[m], c.compute(rt::str(shader, ":mode", m), d));
    }
    return {};
}

rt::Result<UpdatePipelines> fetch_update_pipelines(passes::PipelineCache& c) {
    UpdatePipelines p{};
    GL_TRY(fetch_modes(c, "lgh/update_cells.comp", 4, p.cells));
    GL_TRY(fetch_modes(c, "lgh/update_group.comp", 5, p.group));
    GL_TRY(fetch_modes(c, "lgh/update_level1.comp", 2, p.level1));
    GL_TRY(fetch_modes(c, "lgh/update_gather.comp", 2, p.gather));
    GL_TRY(fetch_modes(c, "lgh/update_slots.comp", 2, p.slots));
    GL_TRY_ASSIGN(p.light_ranges, c.compute("lgh/update_light_ranges.comp"));
    GL_TRY_ASSIGN(p.lights, c.compute("lgh/update_lights.comp"));
    return p;
}

// The update's transient scratch: the old header, bitmap and ranks (copied before the cells change), the
// dirty-cell bitmaps of levels 2..L, the changed VPLs' links and class lists (shaders/lgh/update_links.glsl; the
// class lengths right after the dirty bitmaps, so one fill clears both) and the bitmap scan's partials.
struct UpdateScratch {
    uint64_t old_header = 0, old_bits = 0, old_ranks = 0, dirty = 0, dirty_bytes = 0, class_len = 0, next = 0,
             touched = 0, class_cells = 0, dirty_cells = 0, bits_scan = 0, total = 0;
};
UpdateScratch update_scratch(const Plan& plan, uint32_t changed) {
    UpdateScratch s;
    uint64_t o = 0;
    auto take = [&](uint64_t bytes) {
        const uint64_t at = o;
        o += align256(std::max<uint64_t>(bytes, 4));
        return at;
    };
    const uint64_t words = uint64_t(plan.bitmap.total_words) + 1;
    uint64_t dirty_bits = 0;   // cells of levels 2..L (of the most levels the storage holds)
    uint64_t dirty_listed = 0;  // their lists: at most one entry per changed VPL (shared lgh_dirty_list_first)
    for (uint32_t l = 2; l <= plan.max_levels; ++l) {
        const uint64_t r = shared::lgh_level_res(plan.max_levels, l) - 1;
        dirty_bits += r * r * r;
        dirty_listed += std::min<uint64_t>(changed, r * r * r);
    }
    s.old_header = take(sizeof(shared::LghHeader));
    s.old_bits = take(words * 4);
    s.old_ranks = take(words * 4);
    s.dirty_bytes = (dirty_bits + 31) / 32 * 4 + 4;
    s.dirty = take(s.dirty_bytes + k_class_words * 4);
    s.class_len = s.dirty + s.dirty_bytes;
    s.next = take(uint64_t(changed) * 4);
    s.touched = take(uint64_t(changed) * 4);
    s.class_cells = take(uint64_t(changed) * 4);
    s.dirty_cells = take(dirty_listed * 4);
    s.bits_scan = take(scan_scratch_bytes(words));
    s.total = o;
    return s;
}

uint64_t dense_cells(uint32_t max_levels) { return uint64_t(1) << (3 * (std::max(max_levels, 1u) - 1)); }

}  // namespace

std::string update_refusal(uint32_t status) {
    if (status & k_update_unknown_removal) return "a removed VPL lies in a cell that holds none";
    if (status & k_update_outside_root) return "an added VPL lies outside the root cell";
    if (status & k_update_grid_refused)
        return "the VPL count calls for another level count, or the count or an added flux exceeds the fixed-point "
               "exponents' headroom";
    return {};
}

LghCapacity update_capacity(const LghCapacity& cap, uint32_t required_vertices) {
    LghCapacity c = cap;
    c.vertices = uint32_t(std::min<uint64_t>(uint64_t(required_vertices) * 3 / 2 + 64, 0xffffffffu));
    return c;
}

bool update_refit_needed(const LghCapacity& cap, const shared::LghHeader& built) {
    return built.overflow || cap.vertices > 2ull * update_capacity(cap, built.required_vertices).vertices;
}

// --- LghUpdateState

void LghUpdateState::set_grid(const shared::LghHeader& built) {
    has_grid_ = true;
    max_valid_ = shared::lgh_update_max_valid(built.valid_vpls);
    max_flux_ = 2.0f * built.max_flux;
}

rt::Status LghUpdateState::reserve(vk::Context& ctx, const LghCapacity& capacity) {
    // As large as the storage's slots buffer (LghStorage: at least 16 B).
    const uint64_t slots = std::max<uint64_t>(uint64_t(std::max(capacity.vertices, 1u)) * 4, 16);
    if (!spare_ || spare_.size() != slots) {
        GL_TRY_ASSIGN(spare_, vk::Buffer::create(ctx, {slots, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUsage::gpu,
                                                       "lgh.update.slots"}));
        GL_TRY_ASSIGN(free_, vk::Buffer::create(ctx, {slots, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUsage::gpu,
                                                      "lgh.update.free"}));
        spare_state_ = free_state_ = {};
    }
    if (counts_ && max_levels_ == capacity.max_levels) return {};
    const uint64_t bytes = dense_cells(capacity.max_levels) * 4;
    if (bytes > (512ull << 20))
        return rt::Error{rt::str("lgh update: ", capacity.max_levels, " levels need ", bytes >> 20,
                                 " MiB of per-cell counts (at most 512 MiB)")};
    GL_TRY_ASSIGN(counts_, vk::Buffer::create(ctx, {bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUsage::gpu,
                                                    "lgh.update.counts"}));
    GL_TRY_ASSIGN(heads_, vk::Buffer::create(ctx, {bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUsage::gpu,
                                                   "lgh.update.heads"}));
    GL_TRY_ASSIGN(status_, vk::Buffer::create(ctx, {k_status_bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUsage::gpu,
                                                    "lgh.update.status"}));
    max_levels_ = capacity.max_levels;
    states_[0] = states_[1] = states_[2] = {};
    return {};
}

LghUpdateState::Handles LghUpdateState::import_into(graph::FrameGraph& graph, bool with_spare) {
    const vk::Buffer* bufs[5] = {&counts_, &heads_, &status_, &spare_, &free_};
    const char* names[5] = {"lgh.update.counts", "lgh.update.heads", "lgh.update.status", "lgh.update.slots",
                            "lgh.update.free"};
    graph::ResourceState* states[5] = {&states_[0], &states_[1], &states_[2], &spare_state_, &free_state_};
    BufferHandle* out[5] = {&handles_.counts, &handles_.heads, &handles_.status, &handles_.spare, &handles_.free};
    handles_ = {};
    for (int i = 0; i < (with_spare ? 5 : 3); ++i) {
        *out[i] = passes::import_buffer(graph, names[i], *bufs[i], *states[i]);
    }
    return handles_;
}

void LghUpdateState::end_frame(const graph::FrameGraph& graph) {
    const BufferHandle hs[5] = {handles_.counts, handles_.heads, handles_.status, handles_.spare, handles_.free};
    graph::ResourceState* states[5] = {&states_[0], &states_[1], &states_[2], &spare_state_, &free_state_};
    for (int i = 0; i < 5; ++i) {
        if (!hs[i].valid()) continue;
        const graph::ResourceState s = graph.final_state(hs[i]);
        if (s.stage != 0) *states[i] = s;
    }
}

void LghUpdateState::swap_slots_with(LghStorage& storage) { storage.swap_slots(spare_, spare_state_); }

rt::Result<uint32_t> LghUpdateState::read_status(vk::Context& ctx) const {
    uint32_t s = 0;
    GL_TRY(vk::download(ctx, status_, &s, sizeof(s)));
    return s;
}

rt::Result<std::vector<uint32_t>> LghUpdateState::read_counts(vk::Context& ctx) const {
    return vk::download_vector<uint32_t>(ctx, counts_, size_t(counts_.size() / 4));
}

// --- passes

rt::Status add_lgh_update_counts(graph::FrameGraph& g, const LghEnv& env, const LghInput& input,
                                 const LghStorage& storage, const LghHandles& built, LghUpdateState& state) {
    GL_TRY_ASSIGN(const UpdatePipelines up, fetch_update_pipelines(env.pipelines));
    const LghUpdateState::Handles sh = state.import_into(g, false);
    struct Data {
        BufferHandle vpls, header, counts, heads;
    };
    vk::Context* ctx = &env.ctx;
    const uint32_t capacity = std::max(input.capacity, 1u);
    const VkDeviceSize vpl_offset = input.vpl_offset;
    const VkBuffer header_buf = storage.header().handle();
    g.add_pass<Data>(
        "lgh-update-counts",
        [&](graph::Builder& b, Data& d) {
            d.vpls = b.read(input.vpls, Access::storage_read_compute);
            d.header = b.read(built.header, Access::storage_read_compute);
            d.counts = b.write(sh.counts, Access::storage_read_write_compute);   // cleared in the pass, then counted
            d.heads = b.write(sh.heads, Access::storage_write_compute);           // cleared: no list yet
        },
        [=](graph::PassContext& pc, const Data& d) {
            Recorder r(*ctx, pc.cmd(), header_buf);
            r.fill(pc.buffer(d.counts), 0, VK_WHOLE_SIZE, 0);
            r.fill(pc.buffer(d.heads), 0, VK_WHOLE_SIZE, 0);
            r.barrier();
            r.use(up.cells[3], CellsPush{r.address(pc.buffer(d.vpls)) + vpl_offset, 0, r.address(pc.buffer(d.counts)), 0,
                                         r.address(pc.buffer(d.counts)), capacity, 0, 0, 0, 0.0f, 0, 0, 0, 0});
            r.linear(capacity);
        });
    return {};
}

rt::Result<LghHandles> add_lgh_update(graph::FrameGraph& g, const LghEnv& env, const LghUpdateInput& input,
                                      LghStorage& storage, LghUpdateState& state, const LghParams& params) {
    if (params.accumulation != Accumulation::fixed64 || storage.capacity().accumulation != Accumulation::fixed64)
        return rt::Error{"lgh update: the dynamic update needs fixed-point sums (lgh.deterministic=on)"};
    if (!storage.built()) return rt::Error{"lgh update: the storage holds no hierarchy to update"};
    if (!state.has_grid()) return rt::Error{"lgh update: the storage's hierarchy was not built on an update grid"};
    if ((input.removed.count && !input.removed.vpls.valid()) || (input.added.count && !input.added.vpls.valid()))
        return rt::Error{"lgh update: a changed-VPL buffer handle is invalid"};
    const uint64_t changed = uint64_t(input.removed.count) + input.added.count;
    if (input.paired && input.removed.count != input.added.count)
        return rt::Error{rt::str("lgh update: paired changes need as many added as removed VPLs (", input.removed.count,
                                 " removed, ", input.added.count, " added)")};
    if (changed * 8 > 0xffffffffull) return rt::Error{rt::str("lgh update: ", changed, " changed VPLs (at most 2^29)")};
    const uint32_t max_bins = sort_max_bins(env.ctx.info().limits.maxComputeSharedMemorySize);
    GL_TRY_ASSIGN(const Pipelines pl, fetch_pipelines(env.pipelines, Accumulation::fixed64, max_bins));
    GL_TRY_ASSIGN(const UpdatePipelines up, fetch_update_pipelines(env.pipelines));
    const LghCapacity cap = storage.capacity();
    const Plan plan = make_plan(cap, params, cap.vpls, env.ctx.info().limits.maxComputeWorkGroupCount[0], max_bins);
    const UpdateScratch us = update_scratch(plan, uint32_t(changed));
    if (state.spare_bytes() != storage.slots().size())
        return rt::Error{"lgh update: the update state is not reserved for the storage's capacity"};
    LghHandles h = storage.import_into(g);
    h.rebuilt = false;
    const LghUpdateState::Handles sh = state.import_into(g, true);
    vk::Context* ctx = &env.ctx;
    const VkBuffer header_buf = storage.header().handle();
    const LghUpdateInput in = input;
    const uint32_t max_valid = state.max_valid();
    const float max_flux = state.max_flux();
    const uint64_t words_bytes = (uint64_t(plan.bitmap.total_words) + 1) * 4;
    const uint32_t n_changed = uint32_t(changed);
    const uint32_t max_groups_x = plan.max_groups_x;
    // The first update since a build: the old layout is the build's (vertex i at slot i, the lights compacted).
    const bool first = !storage.by_slot();

    // Changed-VPL addresses (0 for an empty span: the shaders then read none).
    auto change_address = [](Recorder& r, graph::PassContext& pc, BufferHandle b, const LghChange& c) -> uint64_t {
        return c.count ? r.address(pc.buffer(b)) + c.offset : 0;
    };

    // --- lgh-update-cells
    struct CellsData {
        BufferHandle removed, added, header, counts, heads, status, bits, ranks, scratch, count, args;
    };
    const CellsData& cd = g.add_pass<CellsData>(
        "lgh-update-cells",
        [&](graph::Builder& b, CellsData& d) {
            if (in.removed.count) d.removed = b.read(in.removed.vpls, Access::storage_read_compute);
            if (in.added.count && !(in.removed.count && in.added.vpls.index == in.removed.vpls.index))
                d.added = b.read(in.added.vpls, Access::storage_read_compute);
            d.header = b.write(h.header, Access::storage_read_write_compute);
            d.counts = b.write(sh.counts, Access::storage_read_write_compute);
            d.heads = b.write(sh.heads, Access::storage_read_write_compute);
            d.status = b.write(sh.status, Access::storage_read_write_compute);   // cleared in the pass
            d.bits = b.write(h.bits, Access::storage_read_write_compute);
            d.ranks = b.read(h.ranks, Access::storage_read_compute);             // copied aside
            d.scratch = b.write(b.create_buffer("lgh.update.scratch", {us.total}), Access::storage_read_write_compute);
            if (in.count.valid()) d.count = b.read(in.count, Access::storage_read_compute);
            d.args = b.write(b.create_buffer("lgh.update.level1.args", {8 * 12}), Access::storage_write_compute);
        },
        [=](graph::PassContext& pc, const CellsData& d) {
            Recorder r(*ctx, pc.cmd(), header_buf);
            const VkBuffer scratch = pc.buffer(d.scratch);
            // The old layout, for the move: header, bitmap and ranks before the cells change.
            r.copy(pc.buffer(d.header), 0, scratch, us.old_header, sizeof(shared::LghHeader));
            r.copy(pc.buffer(d.bits), 0, scratch, us.old_bits, words_bytes);
            r.copy(pc.buffer(d.ranks), 0, scratch, us.old_ranks, words_bytes);
            r.fill(pc.buffer(d.status), 0, k_status_cleared_bytes, 0);
            if (first) {   // the build's vertices hold slots 0..vertices-1, none is free
                r.copy(pc.buffer(d.header), offsetof(shared::LghHeader, vertices), pc.buffer(d.status),
                       k_status_slots_used_offset, 4);
                r.fill(pc.buffer(d.status), k_status_free_offset, 4, 0);
            }
            r.fill(scratch, us.dirty, us.dirty_bytes + k_class_words * 4, 0);   // the dirty bitmaps, the class counters
            r.barrier();
            const BufferHandle added = d.added.valid() ? d.added : d.removed;
            const CellsPush push{change_address(r, pc, d.removed, in.removed), change_address(r, pc, added, in.added),
                                 r.address(pc.buffer(d.counts)), r.address(pc.buffer(d.bits)),
                                 r.address(pc.buffer(d.status)), in.removed.count, in.added.count, in.vpl_count,
                                 max_valid, max_flux, cap.max_levels, in.paired ? 1u : 0u,
                                 d.count.valid() ? r.address(pc.buffer(d.count)) + in.count_offset : 0,
                                 in.count_capacity};
            for (uint32_t mode = 0; mode < 3; ++mode) {
                r.use(up.cells[mode], push);
                if (mode == 2) r.groups(1);
                else r.linear(n_changed);
                r.barrier();
            }
            const VkDeviceAddress sa = r.address(scratch);
            const GroupPush gp{push.removed, push.added, r.address(pc.buffer(d.heads)), sa + us.next, sa + us.class_len,
                               sa + us.touched, sa + us.class_cells, sa + us.dirty, sa + us.dirty_cells,
                               r.address(pc.buffer(d.args)), in.removed.count, in.added.count, in.paired ? 1u : 0u,
                               n_changed, max_groups_x, cap.max_levels};
            for (uint32_t mode = 0; mode < 4; ++mode) {
                r.use(up.group[mode], gp);
                if (mode == 0 || mode == 2) r.linear(n_changed);   // MODE 2: the touched cells, at most one per entry
                else r.groups(1);
                if (mode < 3) r.barrier();
            }
        });
    h.header = cd.header;
    h.bits = cd.bits;
    BufferHandle counts = cd.counts, heads = cd.heads, status = cd.status, scratch = cd.scratch,
                 level1_args = cd.args;

    // --- lgh-update-layout
    struct LayoutData {
        BufferHandle header, bits, ranks, keys, scratch, args;
    };
    const LayoutData& ld = g.add_pass<LayoutData>(
        "lgh-update-layout",
        [&](graph::Builder& b, LayoutData& d) {
            d.header = b.write(h.header, Access::storage_read_write_compute);
            d.bits = b.write(h.bits, Access::storage_read_write_compute);
            d.ranks = b.write(h.ranks, Access::storage_read_write_compute);
            d.keys = b.write(h.keys, Access::storage_read_write_compute);
            d.scratch = b.write(scratch, Access::storage_read_write_compute);
            d.args = b.write(b.create_buffer("lgh.update.args", {k_args_bytes}), Access::storage_write_compute);
        },
        [=](graph::PassContext& pc, const LayoutData& d) {
            Recorder r(*ctx, pc.cmd(), header_buf);
            const VkDeviceAddress sa = r.address(pc.buffer(d.scratch));
            record_vertex_layout(r, pl, plan, sa + us.bits_scan, r.address(pc.buffer(d.args)), r.address(pc.buffer(d.bits)),
                                 r.address(pc.buffer(d.ranks)), r.address(pc.buffer(d.keys)),
                                 KeptLayout{sa + us.old_header, sa + us.old_bits, sa + us.old_ranks});
        });
    h.header = ld.header;
    h.bits = ld.bits;
    h.ranks = ld.ranks;
    h.keys = ld.keys;
    scratch = ld.scratch;
    const BufferHandle args = ld.args;

    // --- lgh-update-slots
    struct SlotsData {
        BufferHandle header, bits, keys, old_slots, slots, free, sums, lights, status, scratch, args;
    };
    const SlotsData& sd = g.add_pass<SlotsData>(
        "lgh-update-slots",
        [&](graph::Builder& b, SlotsData& d) {
            d.header = b.write(h.header, Access::storage_read_write_compute);   // the light ranges
            d.bits = b.read(h.bits, Access::storage_read_compute);
            d.keys = b.read(h.keys, Access::storage_read_compute);
            if (!first) d.old_slots = b.read(h.slots, Access::storage_read_compute);
            d.slots = b.write(sh.spare, Access::storage_write_compute);
            d.free = b.write(sh.free, Access::storage_read_write_compute);
            d.sums = b.write(h.sums, Access::storage_write_compute);       // a new vertex's slot cleared
            d.lights = b.write(h.lights, Access::storage_write_compute);   // a vanished vertex's slot emptied
            d.status = b.write(status, Access::storage_read_write_compute);
            d.scratch = b.read(scratch, Access::storage_read_compute);
            d.args = b.read(args, Access::indirect);
        },
        [=](graph::PassContext& pc, const SlotsData& d) {
            Recorder r(*ctx, pc.cmd(), header_buf);
            const VkDeviceAddress sa = r.address(pc.buffer(d.scratch));
            const VkDeviceAddress status_address = r.address(pc.buffer(d.status));
            const SlotsPush push{sa + us.old_header, sa + us.old_bits, sa + us.old_ranks,
                                 first ? 0 : r.address(pc.buffer(d.old_slots)), r.address(pc.buffer(d.bits)),
                                 r.address(pc.buffer(d.keys)),
                                 r.address(pc.buffer(d.slots)), r.address(pc.buffer(d.sums)),
                                 r.address(pc.buffer(d.lights)), status_address, r.address(pc.buffer(d.free)),
                                 cap.vertices, first ? 1u : 0u};
            // The vanished vertices' slots freed (by bitmap word), then the stored vertices' taken.
            r.use(up.slots[0], push);
            r.linear(plan.bitmap.total_words - plan.bitmap.cell_words);
            r.barrier();
            r.use(up.slots[1], push);
            r.indirect(pc.buffer(d.args), k_args_all_vertices);
            r.barrier();
            r.use(up.light_ranges, LightRangesPush{status_address, cap.vertices});
            r.groups(1);
        });
    h.header = sd.header;
    h.slots = sd.slots;   // the second buffer from here on
    h.sums = sd.sums;
    h.lights = sd.lights;
    status = sd.status;

    // --- lgh-update-level1
    struct Level1Data {
        BufferHandle removed, added, header, bits, ranks, sums, slots, lights, heads, scratch, args, gather_args;
    };
    const Level1Data& l1 = g.add_pass<Level1Data>(
        "lgh-update-level1",
        [&](graph::Builder& b, Level1Data& d) {
            if (in.removed.count) d.removed = b.read(in.removed.vpls, Access::storage_read_compute);
            if (in.added.count && !(in.removed.count && in.added.vpls.index == in.removed.vpls.index))
                d.added = b.read(in.added.vpls, Access::storage_read_compute);
            d.header = b.read(h.header, Access::storage_read_compute);
            d.bits = b.read(h.bits, Access::storage_read_compute);
            d.ranks = b.read(h.ranks, Access::storage_read_compute);
            d.sums = b.write(h.sums, Access::storage_read_write_compute);
            d.slots = b.read(h.slots, Access::storage_read_compute);
            d.lights = b.write(h.lights, Access::storage_write_compute);
            d.heads = b.write(heads, Access::storage_read_write_compute);   // read, then reset to 0
            d.scratch = b.read(scratch, Access::storage_read_compute);
            d.args = b.read(level1_args, Access::indirect);
            d.gather_args = b.write(b.create_buffer("lgh.update.gather.args", {k_gather_args * 12}),
                                    Access::storage_write_compute);
        },
        [=](graph::PassContext& pc, const Level1Data& d) {
            Recorder r(*ctx, pc.cmd(), header_buf);
            const BufferHandle added = d.added.valid() ? d.added : d.removed;
            const VkDeviceAddress sa = r.address(pc.buffer(d.scratch));
            // The gather's arguments, now that the layout's per-level vertex counts are known.
            GroupPush gp{};
            gp.class_len = sa + us.class_len;
            gp.args = r.address(pc.buffer(d.gather_args));
            gp.max_groups_x = max_groups_x;
            r.use(up.group[4], gp);
            r.groups(1);
            Level1Push push{change_address(r, pc, d.removed, in.removed), change_address(r, pc, added, in.added),
                            r.address(pc.buffer(d.bits)), r.address(pc.buffer(d.ranks)), r.address(pc.buffer(d.sums)),
                            r.address(pc.buffer(d.slots)), r.address(pc.buffer(d.lights)),
                            r.address(pc.buffer(d.heads)), sa + us.next, sa + us.class_len, sa + us.class_cells,
                            sa + us.touched, in.removed.count, 0};
            for (uint32_t cls = 0; cls < 8; ++cls) {
                push.cls = cls;
                r.use(up.level1[0], push);
                r.indirect(pc.buffer(d.args), cls);
                r.barrier();
            }
            r.use(up.level1[1], push);
            r.linear(n_changed);   // the touched cells: at most one per changed VPL
        });
    h.sums = l1.sums;
    h.lights = l1.lights;
    heads = l1.heads;
    const BufferHandle gather_args = l1.gather_args;

    // --- lgh-update-gather: levels 2..L in turn, the corners of each level's marked cells (one pass: most levels
    // gather only a few vertices)
    struct GData {
        BufferHandle header, args, bits, ranks, keys, sums, slots, lights, scratch;
    };
    const GData& gd = g.add_pass<GData>(
        "lgh-update-gather",
        [&](graph::Builder& b, GData& d) {
            d.header = b.read(h.header, Access::storage_read_compute);
            d.args = b.read(gather_args, Access::indirect);
            d.bits = b.read(h.bits, Access::storage_read_compute);
            d.ranks = b.read(h.ranks, Access::storage_read_compute);
            d.keys = b.read(h.keys, Access::storage_read_compute);
            d.sums = b.write(h.sums, Access::storage_read_write_compute);
            d.slots = b.read(h.slots, Access::storage_read_compute);
            d.lights = b.write(h.lights, Access::storage_write_compute);
            d.scratch = b.read(scratch, Access::storage_read_compute);
        },
        [=](graph::PassContext& pc, const GData& d) {
            Recorder r(*ctx, pc.cmd(), header_buf);
            const VkDeviceAddress sa = r.address(pc.buffer(d.scratch));
            for (uint32_t l = 2; l <= cap.max_levels; ++l) {
                const GatherDirtyPush push{r.address(pc.buffer(d.bits)),  r.address(pc.buffer(d.ranks)),
                                           r.address(pc.buffer(d.keys)),  r.address(pc.buffer(d.sums)),
                                           r.address(pc.buffer(d.slots)), r.address(pc.buffer(d.lights)),
                                           sa + us.dirty,                 sa + us.class_len + k_dirty_len_word * 4,
                                           sa + us.dirty_cells,           n_changed,
                                           cap.max_levels,                l};
                for (uint32_t by_list = 0; by_list < 2; ++by_list) {   // one of the two has 0 groups
                    r.use(up.gather[by_list], push);
                    r.indirect(pc.buffer(d.args), 2 * (l - 2) + (by_list ? 0 : 1));
                }
                r.barrier();
            }
        });
    h.sums = gd.sums;
    h.lights = gd.lights;

    // --- lgh-update-lights: after a build only, every vertex's light at its slot
    if (first) {
        struct LData {
            BufferHandle header, args, keys, slots, sums, lights;
        };
        const LData& xd = g.add_pass<LData>(
            "lgh-update-lights",
            [&](graph::Builder& b, LData& d) {
                d.header = b.read(h.header, Access::storage_read_compute);
                d.args = b.read(args, Access::indirect);
                d.keys = b.read(h.keys, Access::storage_read_compute);
                d.slots = b.read(h.slots, Access::storage_read_compute);
                d.sums = b.read(h.sums, Access::storage_read_compute);
                d.lights = b.write(h.lights, Access::storage_write_compute);
            },
            [=](graph::PassContext& pc, const LData& d) {
                Recorder r(*ctx, pc.cmd(), header_buf);
                r.use(up.lights, LightsPush{r.address(pc.buffer(d.keys)), r.address(pc.buffer(d.slots)),
                                            r.address(pc.buffer(d.sums)), r.address(pc.buffer(d.lights))});
                r.indirect(pc.buffer(d.args), k_args_all_vertices);
            });
        h.lights = xd.lights;
    }
    g.export_resource(h.header);
    g.export_resource(status);
    g.export_resource(counts);
    g.export_resource(heads);
    return h;
}

// --- GpuLghUpdater

rt::Result<LghUpdateRun> GpuLghUpdater::build_once(const vk::Buffer& vpls, const vk::Buffer& count, uint32_t capacity,
                                                   const LghGrid& grid) {
    graph::FrameGraph g(1, 1);
    LghInput in = import_vpl_input(g, vpls, count, capacity);
    in.grid = grid;
    const LghEnv env{ctx_, pipelines_};
    GL_TRY_ASSIGN(const LghHandles h, add_lgh_build(g, env, in, storage_, params_));
    GL_TRY(add_lgh_update_counts(g, env, in, storage_, h, state_));
    GL_TRY(g.compile());
    GL_TRY_ASSIGN(graph::ExecuteResult ex, backend_.execute(g));
    storage_.end_frame(g, true);
    state_.end_frame(g);
    LghUpdateRun run;
    run.timings = std::move(ex.timings);
    GL_TRY_ASSIGN(run.header, storage_.read_header(ctx_));
    return run;
}

rt::Status GpuLghUpdater::grow(uint32_t required_vertices) {
    GL_TRY(storage_.reserve(ctx_, update_capacity(storage_.capacity(), required_vertices)));
    return state_.reserve(ctx_, storage_.capacity());
}

rt::Result<LghUpdateRun> GpuLghUpdater::build_on(const vk::Buffer& vpls, const vk::Buffer& count, uint32_t capacity,
                                                 const LghGrid& grid) {
    capacity = std::max(capacity, 1u);
    if (!storage_.holds(capacity, Accumulation::fixed64))
        GL_TRY(storage_.reserve(ctx_, estimate_capacity(capacity, Accumulation::fixed64)));
    GL_TRY(state_.reserve(ctx_, storage_.capacity()));
    GL_TRY_ASSIGN(LghUpdateRun run, build_once(vpls, count, capacity, grid));
    if (update_refit_needed(storage_.capacity(), run.header)) {
        GL_TRY(grow(run.header.required_vertices));
        GL_TRY_ASSIGN(LghUpdateRun again, build_once(vpls, count, capacity, grid));
        if (again.header.overflow)
            return rt::Error{rt::str("lgh update: still over capacity after growing the storage to ",
                                     storage_.capacity().vertices, " vertices (needed ", again.header.required_vertices, ")")};
        again.timings.insert(again.timings.begin(), run.timings.begin(), run.timings.end());
        run = std::move(again);
    }
    header_ = run.header;
    if (grid.mode == LghGrid::Mode::update) state_.set_grid(header_);
    return run;
}

rt::Result<LghUpdateRun> GpuLghUpdater::build(const vk::Buffer& vpls, const vk::Buffer& count, uint32_t capacity) {
    LghGrid grid;
    grid.mode = LghGrid::Mode::update;
    grid.margin = margin_;
    return build_on(vpls, count, capacity, grid);
}

rt::Result<LghUpdateRun> GpuLghUpdater::update(const vk::Buffer& removed, uint32_t n_removed, const vk::Buffer& added,
                                               uint32_t n_added, const vk::Buffer& all, const vk::Buffer& all_count,
                                               uint32_t all_capacity, bool paired) {
    if (!storage_.built()) return rt::Error{"lgh update: nothing built to update (GpuLghUpdater::build first)"};
    if (uint64_t(n_removed) * sizeof(shared::Vpl) > removed.size() || uint64_t(n_added) * sizeof(shared::Vpl) > added.size())
        return rt::Error{rt::str("lgh update: ", n_removed, " removed / ", n_added, " added VPLs exceed their buffers")};
    uint32_t vpl_count = 0;
    GL_TRY(vk::download(ctx_, all_count, &vpl_count, sizeof(vpl_count)));
    vpl_count = std::min(vpl_count, all_capacity);
    LghUpdateRun run;
    std::string reason;
    if (all_capacity > storage_.capacity().vpls) {
        reason = rt::str(all_capacity, " VPL slots, the storage holds ", storage_.capacity().vpls);
    } else {
        graph::FrameGraph g(1, 1);
        LghUpdateInput in;
        in.removed = {passes::import_buffer(g, "lgh.update.removed", removed), 0, n_removed};
        in.added = added.handle() == removed.handle()
                       ? LghChange{in.removed.vpls, 0, n_added}
                       : LghChange{passes::import_buffer(g, "lgh.update.added", added), 0, n_added};
        in.vpl_count = vpl_count;
        in.paired = paired;
        GL_TRY_ASSIGN(const LghHandles h, add_lgh_update(g, LghEnv{ctx_, pipelines_}, in, storage_, state_, params_));
        (void)h;
        GL_TRY(g.compile());
        GL_TRY_ASSIGN(graph::ExecuteResult ex, backend_.execute(g));
        storage_.end_frame(g, false);
        state_.end_frame(g);
        state_.swap_slots_with(storage_);
        run.timings = std::move(ex.timings);
        GL_TRY_ASSIGN(run.header, storage_.read_header(ctx_));
        GL_TRY_ASSIGN(run.status, state_.read_status(ctx_));
        reason = update_refusal(run.status);
        }
    bool same_grid = false;   // only the storage was too small: rebuild on the same grid
    if (reason.empty() && run.header.overflow) {
        reason = rt::str("the new layout needs ", run.header.required_vertices, " vertices, the storage holds ",
                         storage_.capacity().vertices);
        same_grid = true;
        GL_TRY(grow(run.header.required_vertices));
    }
    if (reason.empty()) {
        header_ = run.header;
        return run;
    }
    std::vector<graph::PassTiming> timings = std::move(run.timings);
    const uint32_t status = run.status;
    if (same_grid) {
        LghGrid grid;
        grid.mode = LghGrid::Mode::given;
        grid.given = header_;
        GL_TRY_ASSIGN(run, build_on(all, all_count, all_capacity, grid));
    } else {
        GL_TRY_ASSIGN(run, build(all, all_count, all_capacity));
    }
    timings.insert(timings.end(), run.timings.begin(), run.timings.end());
    run.timings = std::move(timings);
    run.rebuilt = true;
    run.reason = reason;
    run.status = status;
    return run;
}

}  // namespace render::lgh
