#include "render/lgh/build.h"

#include <algorithm>

#include "render/lgh/gpu_steps.h"
#include "render/passes/pass_env.h"
#include "render/vk/context.h"

namespace render::lgh {

using graph::Access;
using graph::BufferHandle;

namespace {

struct Addresses {
    VkDeviceAddress header, bits, ranks, keys, sums, lights;
};

Addresses storage_addresses(const LghStorage& s) {
    return {s.header().address(), s.bits().address(), s.ranks().address(),
            s.keys().address(),   s.sums().address(), s.lights().address()};
}

}  // namespace

std::vector<std::string> lgh_pass_names(BuildMode mode, uint32_t max_levels, const std::string& prefix) {
    std::vector<std::string> n{prefix + "lgh-bounds"};
    if (mode == BuildMode::gather) {
        n.push_back(prefix + "lgh-sort");
        n.push_back(prefix + "lgh-cells");
        n.push_back(prefix + "lgh-level1");
        for (uint32_t l = 2; l <= max_levels; ++l) n.push_back(prefix + "lgh-gather-" + std::to_string(l));
    } else {
        n.push_back(prefix + "lgh-cells");
        for (uint32_t l = 1; l <= max_levels; ++l) n.push_back(prefix + "lgh-scatter-all-" + std::to_string(l));
    }
    n.push_back(prefix + "lgh-compact");
    return n;
}

uint64_t lgh_scratch_bytes(const LghCapacity& capacity, const LghParams& params, uint32_t input_capacity,
                           uint32_t max_compute_shared_bytes) {
    return scratch_layout(capacity, params, input_capacity, sort_max_bins(max_compute_shared_bytes)).total + k_args_bytes;
}

LghHandles import_lgh(graph::FrameGraph& graph, LghStorage& storage) {
    LghHandles h = storage.import_into(graph);
    h.rebuilt = false;
    return h;
}

rt::Result<LghHandles> add_lgh_build(graph::FrameGraph& graph, passes::PassEnv& env, const LghInput& input,
                                     LghStorage& storage, const LghParams& params) {
    return add_lgh_build(graph, LghEnv{env.ctx, env.pipelines}, input, storage, params);
}

rt::Result<LghHandles> add_lgh_build(graph::FrameGraph& g, const LghEnv& env, const LghInput& input,
                                     LghStorage& storage, const LghParams& params) {
    const LghCapacity cap = storage.capacity();
    if (!storage.header())
        return rt::Error{"lgh build: the LGH storage has not been created"};
    if (input.capacity > cap.vpls)
        return rt::Error{rt::str("lgh build: ", input.capacity, " VPL slots but the LGH storage is sized for ", cap.vpls,
                                 " (LghStorage::reserve)")};
    if (cap.accumulation != params.accumulation)
        return rt::Error{rt::str("lgh build: the storage holds ", to_string(cap.accumulation), " sums but the build is ",
                                 to_string(params.accumulation), " (lgh.deterministic changed: reserve the storage again)")};
    if (!input.vpls.valid() || !input.count.valid())
        return rt::Error{"lgh build: the VPL buffer or the count buffer handle is invalid"};
    if (params.chunk < 64 || params.chunk > 32768)
        return rt::Error{rt::str("lgh build: chunk ", params.chunk, " out of [64, 32768]")};
    if (input.grid.mode != LghGrid::Mode::fit && params.accumulation != Accumulation::fixed64)
        return rt::Error{"lgh build: an update or given grid needs fixed-point sums (lgh.deterministic=on)"};
    if (input.grid.mode == LghGrid::Mode::given &&
        (input.grid.given.levels < 1 || input.grid.given.levels > cap.max_levels))
        return rt::Error{rt::str("lgh build: the given grid has ", input.grid.given.levels, " levels, the storage holds 1 to ",
                                 cap.max_levels)};
    if (!(input.grid.margin >= 0.0f && input.grid.margin <= 16.0f))
        return rt::Error{rt::str("lgh build: grid margin ", input.grid.margin, " (0 .. 16)")};
    const uint32_t max_bins = sort_max_bins(env.ctx.info().limits.maxComputeSharedMemorySize);
    GL_TRY_ASSIGN(const Pipelines pl, fetch_pipelines(env.pipelines, params.accumulation, max_bins));

    const Plan plan = make_plan(cap, params, std::max(input.capacity, 1u), env.ctx.info().limits.maxComputeWorkGroupCount[0],
                                max_bins);
    const Addresses sa = storage_addresses(storage);
    const VkBuffer header_buf = storage.header().handle();
    const VkBuffer bits_buf = storage.bits().handle();
    const VkBuffer sums_buf = storage.sums().handle();
    LghHandles h = storage.import_into(g);
    h.rebuilt = true;
    const std::string pp = input.pass_prefix, rp = storage.name_prefix();
    const bool same_count = input.count.index == input.vpls.index;
    vk::Context* ctx = &env.ctx;

    // --- lgh-bounds: creates the scratch and the indirect arguments, writes the header.
    struct BoundsData {
        BufferHandle vpls, count, header, scratch, args;
    };
    const BoundsData& bd = g.add_pass<BoundsData>(
        pp + "lgh-bounds",
        [&](graph::Builder& b, BoundsData& d) {
            d.vpls = b.read(input.vpls, Access::storage_read_compute);
            if (!same_count) d.count = b.read(input.count, Access::storage_read_compute);
            d.header = b.write(h.header, Access::storage_read_write_compute);
            d.scratch = b.write(b.create_buffer(rp + "lgh.scratch", {plan.scratch.total}), Access::storage_read_write_compute);
            d.args = b.write(b.create_buffer(rp + "lgh.args", {k_args_bytes}), Access::transfer_dst);
        },
        [=](graph::PassContext& pc, const BoundsData& d) {
            Recorder r(*ctx, pc.cmd(), header_buf);
            const VkDeviceAddress vpls = r.address(pc.buffer(d.vpls)) + input.vpl_offset;
            const VkDeviceAddress count = r.address(pc.buffer(same_count ? d.vpls : d.count)) + input.count_offset;
            const VkDeviceAddress scratch = r.address(pc.buffer(d.scratch));
            record_bounds(r, pl, plan, vpls, count, scratch, params, &input.grid);
            r.fill(pc.buffer(d.args), 0, k_args_bytes, 0);
        });
    h.header = bd.header;
    BufferHandle scratch = bd.scratch, args = bd.args;

    if (params.mode == BuildMode::gather) {
        // --- lgh-sort
        struct SortData {
            BufferHandle vpls, header, scratch;
        };
        const SortData& sd = g.add_pass<SortData>(
            pp + "lgh-sort",
            [&](graph::Builder& b, SortData& d) {
                d.vpls = b.read(input.vpls, Access::storage_read_compute);
                d.header = b.read(h.header, Access::storage_read_compute);
                d.scratch = b.write(scratch, Access::storage_read_write_compute);
            },
            [=](graph::PassContext& pc, const SortData& d) {
                Recorder r(*ctx, pc.cmd(), header_buf);
                const VkDeviceAddress vpls = r.address(pc.buffer(d.vpls)) + input.vpl_offset;
                record_sort(r, pl, plan, vpls, r.address(pc.buffer(d.scratch)));
            });
        scratch = sd.scratch;
    }

    // --- lgh-cells: occupancy, ranks, vertex ranges, runs, keys.
    struct CellsData {
        BufferHandle vpls, header, scratch, args, bits, ranks, keys;
    };
    const bool gather = params.mode == BuildMode::gather;
    const CellsData& cd = g.add_pass<CellsData>(
        pp + "lgh-cells",
        [&](graph::Builder& b, CellsData& d) {
            if (!gather) d.vpls = b.read(input.vpls, Access::storage_read_compute);
            d.header = b.write(h.header, Access::storage_read_write_compute);
            d.scratch = b.write(scratch, Access::storage_read_write_compute);
            d.args = b.write(args, Access::storage_write_compute);
            d.bits = b.write(h.bits, Access::storage_read_write_compute);
            d.ranks = b.write(h.ranks, Access::storage_read_write_compute);
            d.keys = b.write(h.keys, Access::storage_write_compute);
        },
        [=](graph::PassContext& pc, const CellsData& d) {
            Recorder r(*ctx, pc.cmd(), header_buf);
            const VkDeviceAddress vpls = gather ? 0 : r.address(pc.buffer(d.vpls)) + input.vpl_offset;
            r.barrier();  // earlier reads of the bitmap before the clear
            r.fill(bits_buf, 0, VK_WHOLE_SIZE, 0);
            r.barrier();
            record_cells(r, pl, plan, vpls, pc.buffer(d.scratch), r.address(pc.buffer(d.scratch)),
                         r.address(pc.buffer(d.args)), sa.bits, sa.ranks, sa.keys, gather);
        });
    h.header = cd.header;
    h.bits = cd.bits;
    h.ranks = cd.ranks;
    h.keys = cd.keys;
    scratch = cd.scratch;
    args = cd.args;

    if (gather) {
        // --- lgh-level1
        struct L1Data {
            BufferHandle header, scratch, args, bits, ranks, keys, sums;
        };
        const L1Data& ld = g.add_pass<L1Data>(
            pp + "lgh-level1",
            [&](graph::Builder& b, L1Data& d) {
                d.header = b.write(h.header, Access::storage_read_write_compute);
                d.scratch = b.write(scratch, Access::storage_read_write_compute);
                d.args = b.read(args, Access::indirect);
                d.args = b.write(d.args, Access::storage_write_compute);
                d.bits = b.read(h.bits, Access::storage_read_compute);
                d.ranks = b.read(h.ranks, Access::storage_read_compute);
                d.keys = b.read(h.keys, Access::storage_read_compute);
                d.sums = b.write(h.sums, Access::storage_write_compute);
            },
            [=](graph::PassContext& pc, const L1Data& d) {
                Recorder r(*ctx, pc.cmd(), header_buf);
                record_level1(r, pl, plan, r.address(pc.buffer(d.scratch)), pc.buffer(d.args), r.address(pc.buffer(d.args)),
                              sa.bits, sa.ranks, sa.keys, sa.sums, params.chunk);
            });
        h.header = ld.header;
        h.sums = ld.sums;
        scratch = ld.scratch;
        args = ld.args;
        // --- lgh-gather-<l>
        for (uint32_t l = 2; l <= cap.max_levels; ++l) {
            struct GData {
                BufferHandle header, args, bits, ranks, keys, sums;
            };
            const GData& gd = g.add_pass<GData>(
                pp + "lgh-gather-" + std::to_string(l),
                [&](graph::Builder& b, GData& d) {
                    d.header = b.read(h.header, Access::storage_read_compute);
                    d.args = b.read(args, Access::indirect);
                    d.bits = b.read(h.bits, Access::storage_read_compute);
                    d.ranks = b.read(h.ranks, Access::storage_read_compute);
                    d.keys = b.read(h.keys, Access::storage_read_compute);
                    d.sums = b.write(h.sums, Access::storage_read_write_compute);
                },
                [=](graph::PassContext& pc, const GData& d) {
                    Recorder r(*ctx, pc.cmd(), header_buf);
                    record_gather(r, pl, pc.buffer(d.args), l, sa.bits, sa.ranks, sa.keys, sa.sums);
                });
            h.sums = gd.sums;
        }
    } else {
        for (uint32_t l = 1; l <= cap.max_levels; ++l) {
            struct SData {
                BufferHandle vpls, header, bits, ranks, sums;
            };
            const SData& sd = g.add_pass<SData>(
                pp + "lgh-scatter-all-" + std::to_string(l),
                [&](graph::Builder& b, SData& d) {
                    d.vpls = b.read(input.vpls, Access::storage_read_compute);
                    d.header = b.read(h.header, Access::storage_read_compute);
                    d.bits = b.read(h.bits, Access::storage_read_compute);
                    d.ranks = b.read(h.ranks, Access::storage_read_compute);
                    d.sums = b.write(h.sums, Access::storage_read_write_compute);
                },
                [=](graph::PassContext& pc, const SData& d) {
                    Recorder r(*ctx, pc.cmd(), header_buf);
                    if (l == 1) {
                        r.barrier();
                        r.fill(sums_buf, 0, VK_WHOLE_SIZE, 0);
                        r.barrier();
                    }
                    record_scatter_all(r, pl, plan, r.address(pc.buffer(d.vpls)) + input.vpl_offset, l, sa.bits,
                                       sa.ranks, sa.sums);
                });
            h.sums = sd.sums;
        }
    }

    // --- lgh-compact
    h = add_compact_pass(g, pp + "lgh-compact", env.ctx, pl, plan, header_buf, h, scratch, args);
    g.export_resource(h.header);
    return h;
}

}  // namespace render::lgh
