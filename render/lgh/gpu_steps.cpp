#include "render/lgh/gpu_steps.h"

#include <algorithm>
#include <cassert>

#include "render/vk/check.h"
#include "render/vk/cmd.h"
#include "render/vk/context.h"
#include "render/vk/pipeline.h"
#include "render/lgh/build.h"
#include "shared/lgh.h"

namespace render::lgh {
namespace {

uint64_t align256(uint64_t x) { return (x + 255) & ~uint64_t(255); }
uint32_t div_up(uint64_t a, uint64_t b) { return uint32_t((a + b - 1) / b); }

// Push-constant blocks (scalar layout: 64-bit addresses first, then 32-bit values).
struct BoundsPush { uint64_t vpls, count, partials; uint32_t capacity, per_thread; };
struct ParamsPush {
    uint64_t count, partials;
    uint32_t capacity, groups, max_levels;
    float min_root_size;
    uint32_t fixed_point, grid_mode;
    float margin;
    glm::vec3 grid_lo, grid_hi;
    uint32_t grid_levels;
    int32_t grid_flux_exp, grid_weight_exp;
    float grid_max_flux;
};
struct KeysPush { uint64_t vpls, keys, vals, bits; uint32_t capacity, sentinel; };
struct SortCountPush { uint64_t keys, counts; uint32_t n, tile, tiles, shift, bins; };
struct SortScatterPush { uint64_t keys_in, vals_in, offsets, keys_out, vals_out; uint32_t n, tile, tiles, shift, bins, identity; };
struct RecordsPush { uint64_t vpls, dest, records; uint32_t capacity; };
struct ScanPush { uint64_t src, dst, sums; uint32_t n; };
struct ScanAddPush { uint64_t dst, offsets; uint32_t n; };
struct CellsPush { uint64_t keys, bits, flags; uint32_t n, sentinel; };
struct RunsPush { uint64_t keys, scan, runs, class_first; uint32_t n, sentinel; };
struct DilatePush { uint64_t bits; uint32_t level; };
struct FinalizePush { uint64_t ranks, args; uint32_t capacity, max_groups_x; };
struct EnumeratePush { uint64_t bits, ranks, keys, kept_header, kept_bits, kept_ranks; uint32_t words, capacity; };
struct Level1Push {
    uint64_t bits, ranks, keys, runs, class_first, records, sums, heavy, heavy_entry, heavy_map, partials;
    uint32_t chunk, heavy_capacity, chunk_capacity, cls;
};
struct HeavyArgsPush { uint64_t args, class_first; uint32_t chunk_capacity, max_groups_x, which; };
struct GatherPush { uint64_t bits, ranks, keys, sums; uint32_t level; };
struct CompactPush { uint64_t keys, sums, flags, lights; uint32_t capacity; };
struct FinalizeLightsPush { uint64_t prefix; };
struct ScatterAllPush { uint64_t vpls, bits, ranks, sums; uint32_t capacity, level; };

}  // namespace

rt::Result<Pipelines> fetch_pipelines(passes::PipelineCache& c, Accumulation acc, uint32_t max_bins) {
    const std::string sfx = acc == Accumulation::fixed64 ? "_fixed.comp" : "_float.comp";
    Pipelines p{};
    auto get = [&](const std::string& shader) { return c.compute(shader); };
    GL_TRY_ASSIGN(p.bounds, get("lgh/bounds.comp"));
    GL_TRY_ASSIGN(p.params, get("lgh/params.comp"));
    GL_TRY_ASSIGN(p.keys, get("lgh/keys.comp"));
    vk::ComputePipelineDesc mark{"lgh/keys.comp"};
    mark.spec.set(0, 1u);
    GL_TRY_ASSIGN(p.keys_mark, c.compute("lgh/keys.comp:mark", mark));
    for (auto [out, shader] : {std::pair{&p.sort_count, "lgh/sort_count.comp"}, std::pair{&p.sort_scatter, "lgh/sort_scatter.comp"},
                               std::pair{&p.sort_inverse, "lgh/sort_scatter_inverse.comp"}}) {
        vk::ComputePipelineDesc d{shader};
        d.spec.set(0, max_bins);
        GL_TRY_ASSIGN(*out, c.compute(rt::str(shader, ":bins", max_bins), d));
    }
    GL_TRY_ASSIGN(p.records, get("lgh/records.comp"));
    GL_TRY_ASSIGN(p.scan_blocks, get("lgh/scan_blocks.comp"));
    vk::ComputePipelineDesc pop{"lgh/scan_blocks.comp"};
    pop.spec.set(0, 1u);
    GL_TRY_ASSIGN(p.scan_popcount, c.compute("lgh/scan_blocks.comp:popcount", pop));
    GL_TRY_ASSIGN(p.scan_add, get("lgh/scan_add.comp"));
    GL_TRY_ASSIGN(p.cells, get("lgh/cells.comp"));
    GL_TRY_ASSIGN(p.dilate, get("lgh/dilate.comp"));
    GL_TRY_ASSIGN(p.finalize, get("lgh/finalize.comp"));
    GL_TRY_ASSIGN(p.runs, get("lgh/runs.comp"));
    GL_TRY_ASSIGN(p.enumerate, get("lgh/enumerate.comp"));
    GL_TRY_ASSIGN(p.level1_heavy, get("lgh/level1_heavy" + sfx));
    GL_TRY_ASSIGN(p.level1_chunks, get("lgh/level1_chunks" + sfx));
    GL_TRY_ASSIGN(p.level1_class, get("lgh/level1_class" + sfx));
    GL_TRY_ASSIGN(p.heavy_args, get("lgh/heavy_args.comp"));
    GL_TRY_ASSIGN(p.gather, get("lgh/gather" + sfx));
    GL_TRY_ASSIGN(p.emit, get("lgh/emit" + sfx));
    GL_TRY_ASSIGN(p.compact, get("lgh/compact" + sfx));
    GL_TRY_ASSIGN(p.finalize_lights, get("lgh/finalize_lights.comp"));
    GL_TRY_ASSIGN(p.scatter_all, get("lgh/scatter_all" + sfx));
    return p;
}

uint64_t scan_scratch_bytes(uint64_t n) {
    uint64_t total = 0;
    uint64_t blocks = (n + k_scan_block - 1) / k_scan_block;
    while (true) {
        total += align256(std::max<uint64_t>(blocks, 1) * 4);
        if (blocks <= 1) break;
        blocks = (blocks + k_scan_block - 1) / k_scan_block;
    }
    return total;
}

namespace {

// Digits of at most log2(max_bins) bits (the per-lane histograms of a tile live in shared memory), as few
// passes as that allows, the bits spread evenly over them.
void fill_sort_plan(Plan& p, uint32_t max_bins) {
    p.key_bits = 3 * (p.max_levels - 1);
    p.sentinel = 1u << p.key_bits;
    const uint32_t bits = p.key_bits + 1;
    uint32_t max_digit = 0;
    while ((2u << max_digit) <= max_bins && max_digit < 12) ++max_digit;
    p.sort_passes = (bits + max_digit - 1) / max_digit;
    p.digit_bits = (bits + p.sort_passes - 1) / p.sort_passes;
    p.bins = 1u << p.digit_bits;
    p.tiles = div_up(p.capacity, k_sort_tile);
}


}  // namespace

uint32_t sort_max_bins(uint32_t shared_bytes) {
    uint32_t bins = 256;
    while (bins * 2 * 8 * 4 <= shared_bytes && bins < 1024) bins *= 2;
    return bins;
}

ScratchLayout scratch_layout(const LghCapacity& cap, const LghParams& params, uint32_t input_capacity, uint32_t max_bins) {
    Plan p;
    p.capacity = std::max(input_capacity, 1u);
    p.max_levels = cap.max_levels;
    fill_sort_plan(p, max_bins);
    const BitmapLayout b = bitmap_layout(cap.max_levels);
    const uint64_t n = p.capacity;
    const uint64_t v = std::max(cap.vertices, 1u);
    const uint32_t chunk = std::max(params.chunk, 64u);
    const uint64_t heavy_cap = n / chunk + 16, chunk_cap = 2 * n / chunk + 16;
    const uint64_t sums_per = sums_bytes_per_vertex(cap.accumulation);
    ScratchLayout s;
    uint64_t at = 0;
    auto take = [&](uint64_t bytes) {
        const uint64_t o = at;
        at += align256(std::max<uint64_t>(bytes, 16));
        return o;
    };
    const uint32_t bounds_groups = div_up(n, 256ull * k_bounds_per_thread);
    s.partials = take(uint64_t(bounds_groups) * 32);
    if (params.mode == BuildMode::gather) {
        s.keys_a = take(n * 4);
        s.vals_a = take(n * 4);
        s.keys_b = take(n * 4);
        s.vals_b = take(n * 4);
        const uint64_t counts = uint64_t(p.bins) * p.tiles;
        s.counts = take(counts * 4);
        s.counts_scan = take(scan_scratch_bytes(counts));
        s.records = take(n * 36);
        s.run_flags = take((n + 1) * 4);
        s.run_flags_scan = take(scan_scratch_bytes(n + 1));
        s.runs = take((n + 1) * 4);
        s.class_first = take(16 * 4);
        s.heavy = take(heavy_cap * 16);
        s.heavy_entry = take(n * 4);
        s.heavy_map = take(chunk_cap * 4);
        s.heavy_partials = take(chunk_cap * 8 * sums_per);
    }
    s.bits_scan = take(scan_scratch_bytes(uint64_t(b.total_words) + 1));
    s.flags = take((v + 1) * 4);
    s.flags_scan = take(scan_scratch_bytes(v + 1));
    s.total = at;
    return s;
}

Plan make_plan(const LghCapacity& cap, const LghParams& params, uint32_t input_capacity, uint32_t max_groups_x,
               uint32_t max_bins) {
    Plan p;
    p.capacity = std::max(input_capacity, 1u);
    p.vertices = std::max(cap.vertices, 1u);
    p.max_levels = cap.max_levels;
    p.max_groups_x = max_groups_x;
    p.bounds_groups = div_up(p.capacity, 256ull * k_bounds_per_thread);
    fill_sort_plan(p, max_bins);
    p.bitmap = bitmap_layout(cap.max_levels);
    for (uint32_t l = 1; l <= p.max_levels; ++l)
        p.level_words[l - 1] = shared::lgh_level_words(shared::lgh_level_res(p.max_levels, l));
    const uint32_t chunk = std::max(params.chunk, 64u);
    p.heavy_capacity = uint32_t(uint64_t(p.capacity) / chunk + 16);
    p.chunk_capacity = uint32_t(2ull * p.capacity / chunk + 16);
    p.gather = params.mode == BuildMode::gather;
    p.fixed = params.accumulation == Accumulation::fixed64;
    p.max_bins = max_bins;
    p.scratch = scratch_layout(cap, params, input_capacity, max_bins);
    p.sorted_keys = (p.sort_passes % 2 == 1) ? p.scratch.keys_b : p.scratch.keys_a;
    p.dest = (p.sort_passes % 2 == 1) ? p.scratch.vals_b : p.scratch.vals_a;
    return p;
}

// --- Recorder

VkDeviceAddress Recorder::address(VkBuffer b) const {
    VkBufferDeviceAddressInfo ai{VK_STRUCTURE_TYPE_BUFFER_DEVICE_ADDRESS_INFO};
    ai.buffer = b;
    return vkGetBufferDeviceAddress(ctx_.device(), &ai);
}

void Recorder::use_raw(const vk::Pipeline* p, const void* push, size_t size) {
    cmd_.bind(*p);
    cmd_.bindings(vk::Bindings().buffer(0, header_));
    GL_VK_ASSERT(size >= p->push_constant_size(), "pipeline ", p->name(), ": push-constant block is ",
                 p->push_constant_size(), " bytes, the host struct ", size);
    cmd_.push_constants(push, p->push_constant_size());
}

void Recorder::linear(uint64_t threads) { cmd_.dispatch_linear(threads); }

void Recorder::groups(uint64_t groups) {
    if (groups == 0) return;
    const uint64_t max_x = ctx_.info().limits.maxComputeWorkGroupCount[0];
    const uint64_t gx = std::min(groups, max_x);
    cmd_.dispatch(uint32_t(gx), uint32_t((groups + gx - 1) / gx), 1);
}

void Recorder::indirect(VkBuffer args, uint32_t slot) { vkCmdDispatchIndirect(cmd_.handle(), args, VkDeviceSize(slot) * 12); }

void Recorder::barrier() {
    cmd_.memory_barrier(VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                        VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT,
                        VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT |
                            VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                        VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
                            VK_ACCESS_2_UNIFORM_READ_BIT | VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT |
                            VK_ACCESS_2_TRANSFER_WRITE_BIT);
}

void Recorder::fill(VkBuffer b, VkDeviceSize offset, VkDeviceSize size, uint32_t value) {
    cmd_.fill_buffer(b, value, offset, size);
}

void Recorder::copy(VkBuffer src, VkDeviceSize src_offset, VkBuffer dst, VkDeviceSize dst_offset, VkDeviceSize size) {
    const VkBufferCopy region{src_offset, dst_offset, size};
    vkCmdCopyBuffer(cmd_.handle(), src, dst, 1, &region);
}

void Recorder::scan(const Pipelines& pl, VkDeviceAddress src, VkDeviceAddress dst, uint64_t n, VkDeviceAddress scratch,
                    bool popcount) {
    const uint64_t blocks = std::max<uint64_t>((n + k_scan_block - 1) / k_scan_block, 1);
    use(popcount ? pl.scan_popcount : pl.scan_blocks, ScanPush{src, dst, scratch, uint32_t(n)});
    groups(blocks);
    barrier();
    if (blocks > 1) {
        scan(pl, scratch, scratch, blocks, scratch + align256(blocks * 4), false);
        use(pl.scan_add, ScanAddPush{dst, scratch, uint32_t(n)});
        groups(blocks);
        barrier();
    }
}

void Recorder::scan_first(const Pipelines& pl, VkDeviceAddress src, VkDeviceAddress dst, uint64_t n,
                          VkDeviceAddress scratch, VkBuffer args, uint32_t slot) {
    const uint64_t blocks = std::max<uint64_t>((n + k_scan_block - 1) / k_scan_block, 1);
    use(pl.scan_blocks, ScanPush{src, dst, scratch, uint32_t(n)});
    indirect(args, slot);
    barrier();
    if (blocks > 1) {   // the block totals past the scanned blocks are stale: only their own offsets read them
        scan(pl, scratch, scratch, blocks, scratch + align256(blocks * 4), false);
        use(pl.scan_add, ScanAddPush{dst, scratch, uint32_t(n)});
        indirect(args, slot);
        barrier();
    }
}

// --- passes

void record_bounds(Recorder& r, const Pipelines& pl, const Plan& plan, VkDeviceAddress vpls, VkDeviceAddress count,
                   VkDeviceAddress scratch, const LghParams& params, const LghGrid* grid) {
    const VkDeviceAddress partials = scratch + plan.scratch.partials;
    r.use(pl.bounds, BoundsPush{vpls, count, partials, plan.capacity, k_bounds_per_thread});
    r.groups(plan.bounds_groups);
    r.barrier();
    ParamsPush push{count, partials, plan.capacity, plan.bounds_groups, plan.max_levels, params.min_root_size,
                    plan.fixed ? 1u : 0u, 0u, 0.0f, glm::vec3(0.0f), glm::vec3(0.0f), 1u, 0, 0, 0.0f};
    if (grid && grid->mode == LghGrid::Mode::update) {
        push.grid_mode = 1;
        push.margin = grid->margin;
    } else if (grid && grid->mode == LghGrid::Mode::given) {
        push.grid_mode = 2;
        push.grid_lo = grid->given.bounds_lo;
        push.grid_hi = grid->given.bounds_hi;
        push.grid_levels = grid->given.levels;
        push.grid_flux_exp = grid->given.flux_exp;
        push.grid_weight_exp = grid->given.weight_exp;
        push.grid_max_flux = grid->given.max_flux;
    }
    r.use(pl.params, push);
    r.groups(1);
    r.barrier();
}

void record_sort(Recorder& r, const Pipelines& pl, const Plan& plan, VkDeviceAddress vpls, VkDeviceAddress scratch) {
    const ScratchLayout& s = plan.scratch;
    r.use(pl.keys, KeysPush{vpls, scratch + s.keys_a, scratch + s.vals_a, 0, plan.capacity, plan.sentinel});
    r.linear(plan.capacity);
    r.barrier();
    uint64_t in_k = s.keys_a, in_v = s.vals_a, out_k = s.keys_b, out_v = s.vals_b;
    for (uint32_t pass = 0; pass < plan.sort_passes; ++pass) {
        const uint32_t shift = pass * plan.digit_bits;
        const bool last = pass + 1 == plan.sort_passes;
        r.use(pl.sort_count, SortCountPush{scratch + in_k, scratch + s.counts, plan.capacity, k_sort_tile, plan.tiles,
                                           shift, plan.bins});
        r.groups(plan.tiles);
        r.barrier();
        r.scan(pl, scratch + s.counts, scratch + s.counts, uint64_t(plan.bins) * plan.tiles, scratch + s.counts_scan, false);
        r.use(last ? pl.sort_inverse : pl.sort_scatter,
              SortScatterPush{scratch + in_k, scratch + in_v, scratch + s.counts, scratch + out_k, scratch + out_v,
                              plan.capacity, k_sort_tile, plan.tiles, shift, plan.bins, pass == 0 ? 1u : 0u});
        r.groups(plan.tiles);
        r.barrier();
        std::swap(in_k, out_k);
        std::swap(in_v, out_v);
    }
    r.use(pl.records, RecordsPush{vpls, scratch + plan.dest, scratch + s.records, plan.capacity});
    r.linear(plan.capacity);
}

void record_cells(Recorder& r, const Pipelines& pl, const Plan& plan, VkDeviceAddress vpls, VkBuffer scratch_buffer,
                  VkDeviceAddress scratch, VkDeviceAddress args, VkDeviceAddress bits, VkDeviceAddress ranks,
                  VkDeviceAddress keys, bool gather) {
    const ScratchLayout& s = plan.scratch;
    if (gather) {
        r.barrier();  // the sort's accesses to the scratch before the clear
        r.fill(scratch_buffer, s.class_first, 16 * 4, 0);
        r.barrier();
        r.use(pl.cells, CellsPush{scratch + plan.sorted_keys, bits, scratch + s.run_flags, plan.capacity, plan.sentinel});
        r.linear(uint64_t(plan.capacity) + 1);
    } else {
        r.use(pl.keys_mark, KeysPush{vpls, 0, 0, bits, plan.capacity, plan.sentinel});
        r.linear(plan.capacity);
    }
    r.barrier();
    record_vertex_layout(r, pl, plan, scratch + s.bits_scan, args, bits, ranks, keys);
    if (gather) {
        r.scan(pl, scratch + s.run_flags, scratch + s.run_flags, uint64_t(plan.capacity) + 1, scratch + s.run_flags_scan,
               false);
        r.use(pl.runs, RunsPush{scratch + plan.sorted_keys, scratch + s.run_flags, scratch + s.runs,
                                scratch + s.class_first, plan.capacity, plan.sentinel});
        r.linear(plan.capacity);
        r.barrier();
    }
}

void record_vertex_layout(Recorder& r, const Pipelines& pl, const Plan& plan, VkDeviceAddress scan_scratch,
                          VkDeviceAddress args, VkDeviceAddress bits, VkDeviceAddress ranks, VkDeviceAddress keys,
                          const KeptLayout& kept) {
    for (uint32_t l = 1; l <= plan.max_levels; ++l) {
        r.use(pl.dilate, DilatePush{bits, l});
        r.linear(plan.level_words[l - 1]);
        r.barrier();
    }
    r.scan(pl, bits, ranks, uint64_t(plan.bitmap.total_words) + 1, scan_scratch, true);
    r.use(pl.finalize, FinalizePush{ranks, args, plan.vertices, plan.max_groups_x});
    r.groups(1);
    r.barrier();
    const uint32_t vertex_words = plan.bitmap.total_words - plan.bitmap.cell_words;
    r.use(pl.enumerate, EnumeratePush{bits, ranks, keys, kept.header, kept.bits, kept.ranks, vertex_words,
                                      plan.vertices});
    r.linear(vertex_words);
    r.barrier();
}

void record_level1(Recorder& r, const Pipelines& pl, const Plan& plan, VkDeviceAddress scratch, VkBuffer args_buffer,
                   VkDeviceAddress args, VkDeviceAddress bits, VkDeviceAddress ranks, VkDeviceAddress keys,
                   VkDeviceAddress sums, uint32_t chunk) {
    (void)keys;
    const ScratchLayout& s = plan.scratch;
    Level1Push push{bits, ranks, scratch + plan.sorted_keys, scratch + s.runs, scratch + s.class_first,
                    scratch + s.records, sums, scratch + s.heavy, scratch + s.heavy_entry, scratch + s.heavy_map,
                    scratch + s.heavy_partials, chunk, plan.heavy_capacity, plan.chunk_capacity, 0};
    r.use(pl.heavy_args, HeavyArgsPush{args, scratch + s.class_first, plan.chunk_capacity, plan.max_groups_x, 0});
    r.groups(1);
    r.barrier();
    r.use(pl.level1_heavy, push);
    r.indirect(args_buffer, k_args_runs);
    r.barrier();
    r.use(pl.heavy_args, HeavyArgsPush{args, scratch + s.class_first, plan.chunk_capacity, plan.max_groups_x, 1});
    r.groups(1);
    r.barrier();
    r.use(pl.level1_chunks, push);
    r.indirect(args_buffer, k_args_heavy_chunks);
    r.barrier();
    for (uint32_t cls = 0; cls < 8; ++cls) {
        push.cls = cls;
        r.use(pl.level1_class, push);
        r.indirect(args_buffer, k_args_classes + cls);
        r.barrier();
    }
}

void record_gather(Recorder& r, const Pipelines& pl, VkBuffer args_buffer, uint32_t level, VkDeviceAddress bits,
                   VkDeviceAddress ranks, VkDeviceAddress keys, VkDeviceAddress sums) {
    r.use(pl.gather, GatherPush{bits, ranks, keys, sums, level});
    r.indirect(args_buffer, level - 1);
}

void record_scatter_all(Recorder& r, const Pipelines& pl, const Plan& plan, VkDeviceAddress vpls, uint32_t level,
                        VkDeviceAddress bits, VkDeviceAddress ranks, VkDeviceAddress sums) {
    r.use(pl.scatter_all, ScatterAllPush{vpls, bits, ranks, sums, plan.capacity, level});
    r.linear(plan.capacity);
}

void record_compact(Recorder& r, const Pipelines& pl, const Plan& plan, VkDeviceAddress scratch, VkBuffer args_buffer,
                    VkDeviceAddress keys, VkDeviceAddress sums, VkDeviceAddress lights) {
    const ScratchLayout& s = plan.scratch;
    const CompactPush push{keys, sums, scratch + s.flags, lights, plan.vertices};
    // The stored vertices' flags and their scan, not the storage capacity's (finalize: k_args_vertex_scan).
    r.use(pl.emit, push);
    r.indirect(args_buffer, k_args_all_vertices);
    r.barrier();
    r.scan_first(pl, scratch + s.flags, scratch + s.flags, uint64_t(plan.vertices) + 1, scratch + s.flags_scan,
                 args_buffer, k_args_vertex_scan);
    r.use(pl.compact, push);
    r.indirect(args_buffer, k_args_all_vertices);
    r.barrier();
    r.use(pl.finalize_lights, FinalizeLightsPush{scratch + s.flags});
    r.groups(1);
}

LghHandles add_compact_pass(graph::FrameGraph& g, const std::string& name, vk::Context& ctx, const Pipelines& pl,
                            const Plan& plan, VkBuffer header, LghHandles h, graph::BufferHandle scratch,
                            graph::BufferHandle args) {
    struct CData {
        graph::BufferHandle header, scratch, args, keys, sums, lights;
    };
    vk::Context* c = &ctx;
    const CData& xd = g.add_pass<CData>(
        name,
        [&](graph::Builder& b, CData& d) {
            d.header = b.write(h.header, graph::Access::storage_read_write_compute);
            d.scratch = b.write(scratch, graph::Access::storage_read_write_compute);
            d.args = b.read(args, graph::Access::indirect);
            d.keys = b.read(h.keys, graph::Access::storage_read_compute);
            d.sums = b.read(h.sums, graph::Access::storage_read_compute);
            d.lights = b.write(h.lights, graph::Access::storage_write_compute);
        },
        [=](graph::PassContext& pc, const CData& d) {
            Recorder r(*c, pc.cmd(), header);
            record_compact(r, pl, plan, r.address(pc.buffer(d.scratch)), pc.buffer(d.args), r.address(pc.buffer(d.keys)),
                           r.address(pc.buffer(d.sums)), r.address(pc.buffer(d.lights)));
        });
    h.header = xd.header;
    h.lights = xd.lights;
    h.sums = xd.sums;
    h.keys = xd.keys;
    return h;
}

}  // namespace render::lgh
