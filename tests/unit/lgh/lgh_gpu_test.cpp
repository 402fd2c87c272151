// The GPU LGH build (render/lgh) on synthetic VPLs, validation layer on: invariants (energy per level, centres
// in their vertex's support, spreads), agreement with the CPU mirror fed the same VPLs and the GPU's grid
// (1e-4 relative in float, bit-identical raw sums in fixed point), the header against the shared math,
// determinism, the scatter-all baseline against the gather, storage refitting, the count word, invalid VPLs,
// heavy cells at the largest size the tests run, and a frame that imports the LGH instead of rebuilding it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>

#include "render/graph/vulkan_backend.h"
#include "render/lgh/stats.h"
#include "render/lgh/synthetic.h"
#include "render/vk/cmd.h"
#include "tests/support/gpu_test.h"
#include "tests/unit/lgh/lgh_check.h"

namespace {

using lgh_test::Built;
using render::lgh::Accumulation;
using render::lgh::BuildMode;
using render::lgh::LghParams;

LghParams params(Accumulation acc = Accumulation::float32, BuildMode mode = BuildMode::gather) {
    LghParams p;
    p.accumulation = acc;
    p.mode = mode;
    p.min_root_size = 1e-2f;
    return p;
}

class LghGpu : public test::GpuTest {
protected:
    // GPU build, invariants, and the mirror with the GPU's grid: `rel` 0 asks for bit-identical raw sums.
    void build_and_compare(const std::vector<shared::Vpl>& vpls, Accumulation acc, double rel, uint32_t capacity = 0,
                           int64_t count = -1) {
        auto g = lgh_test::build_gpu(ctx(), vpls, params(acc), capacity, count);
        ASSERT_TRUE(g.ok()) << g.error().message;
        const uint32_t n = count < 0 ? uint32_t(vpls.size()) : uint32_t(count);
        EXPECT_EQ(g->header.overflow, 0u);
        EXPECT_EQ(lgh_test::check_invariants(vpls, n, g->header, g->lights, g->keys), "");
        auto c = lgh_test::build_cpu(vpls, params(acc), &g->header, n);
        ASSERT_TRUE(c.ok()) << c.error().message;
        EXPECT_EQ(lgh_test::compare(*g, *c, rel), "");
        last_ = std::move(*g);
    }
    Built last_;
};

TEST_F(LghGpu, RoomFloatMatchesTheMirrorAndKeepsTheInvariants) {
    const auto vpls = render::lgh::synthetic_room_vpls(20000, 1);
    build_and_compare(vpls, Accumulation::float32, 1e-4);
    EXPECT_EQ(last_.header.levels, shared::lgh_level_count(20000));
    EXPECT_EQ(last_.header.valid_vpls, 20000u);
    EXPECT_GT(last_.header.lights, 10000u);
    for (uint32_t l = 1; l <= last_.header.levels; ++l) EXPECT_GT(last_.header.level[l - 1].light_count, 0u) << l;
}

TEST_F(LghGpu, RoomFixedPointIsBitIdenticalToTheMirror) {
    build_and_compare(render::lgh::synthetic_room_vpls(20000, 2), Accumulation::fixed64, 0.0);
    EXPECT_EQ(last_.header.fixed_point, 1u);
}

TEST_F(LghGpu, HeaderGridEqualsTheSharedMathOnTheCpu) {
    const auto vpls = render::lgh::synthetic_room_vpls(5000, 3);
    auto g = lgh_test::build_gpu(ctx(), vpls, params());
    ASSERT_TRUE(g.ok()) << g.error().message;
    auto c = render::cpu::build_lgh_cpu(vpls, {Accumulation::float32, 1e-2f, 0, 1024});   // the CPU's own grid
    ASSERT_TRUE(c.ok()) << c.error().message;
    const shared::LghHeader &a = g->header, &b = c->header;
    EXPECT_EQ(std::memcmp(&a.origin, &b.origin, sizeof(a.origin)), 0);
    EXPECT_EQ(std::memcmp(&a.bounds_lo, &b.bounds_lo, sizeof(a.bounds_lo)), 0);
    EXPECT_EQ(std::memcmp(&a.bounds_hi, &b.bounds_hi, sizeof(a.bounds_hi)), 0);
    EXPECT_EQ(a.root_size, b.root_size);
    EXPECT_EQ(a.inv_h1, b.inv_h1);
    EXPECT_EQ(a.levels, b.levels);
    EXPECT_EQ(a.max_flux, b.max_flux);
    EXPECT_EQ(a.flux_exp, b.flux_exp);
    EXPECT_EQ(a.weight_exp, b.weight_exp);
    EXPECT_EQ(a.total_words, b.total_words);
    for (uint32_t l = 0; l < a.levels; ++l) {
        EXPECT_EQ(a.level[l].spacing, b.level[l].spacing);
        EXPECT_EQ(a.level[l].res, b.level[l].res);
        EXPECT_EQ(a.level[l].word_offset, b.level[l].word_offset);
    }
    // With its own grid the mirror still produces the GPU's hierarchy.
    EXPECT_EQ(lgh_test::compare(*g, *c, 1e-4), "");
}

TEST_F(LghGpu, RebuildsAreBitIdenticalInBothModes) {
    const auto vpls = render::lgh::synthetic_room_vpls(30000, 4);
    for (Accumulation acc : {Accumulation::float32, Accumulation::fixed64}) {
        auto a = lgh_test::build_gpu(ctx(), vpls, params(acc));
        auto b = lgh_test::build_gpu(ctx(), vpls, params(acc));
        ASSERT_TRUE(a.ok() && b.ok());
        EXPECT_EQ(lgh_test::compare(*a, *b, 0.0), "") << render::lgh::to_string(acc);
    }
}

TEST_F(LghGpu, FixedPointDoesNotDependOnTheVplOrder) {
    auto vpls = render::lgh::synthetic_room_vpls(30000, 5);
    auto a = lgh_test::build_gpu(ctx(), vpls, params(Accumulation::fixed64));
    std::mt19937 rng(9);
    std::shuffle(vpls.begin(), vpls.end(), rng);
    auto b = lgh_test::build_gpu(ctx(), vpls, params(Accumulation::fixed64));
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_EQ(lgh_test::compare(*a, *b, 0.0), "");
}

TEST_F(LghGpu, ScatterAllBaselineBuildsTheSameHierarchy) {
    const auto vpls = render::lgh::synthetic_room_vpls(8000, 6);
    for (Accumulation acc : {Accumulation::float32, Accumulation::fixed64}) {
        auto g = lgh_test::build_gpu(ctx(), vpls, params(acc));
        auto s = lgh_test::build_gpu(ctx(), vpls, params(acc, BuildMode::scatter_all));
        ASSERT_TRUE(g.ok() && s.ok());
        EXPECT_EQ(lgh_test::check_invariants(vpls, 8000, s->header, s->lights, s->keys), "");
        // Same storage, same sums up to rounding (float atomics add in any order; fixed point re-centres the
        // upper levels with truncating shifts where scatter-all quantises each VPL directly).
        EXPECT_EQ(lgh_test::compare(*s, *g, 1e-4), "") << render::lgh::to_string(acc);
        if (acc == Accumulation::fixed64) {
            // Level 1 adds the very same integers: bit-identical.
            const uint32_t n1 = g->header.level[0].count;
            ASSERT_EQ(n1, s->header.level[0].count);
            EXPECT_EQ(std::memcmp(g->fixed.data(), s->fixed.data(), n1 * sizeof(shared::LghFixed)), 0);
        }
    }
}

TEST_F(LghGpu, StorageIsRefittedWhenTheVertexCapacityIsWrong) {
    const auto vpls = render::lgh::synthetic_room_vpls(20000, 7);
    auto bufs = render::lgh::upload_vpls(ctx(), vpls, 20000, 20000);
    ASSERT_TRUE(bufs.ok());
    render::lgh::LghRunner runner(ctx(), test::pipeline_cache(ctx()));
    for (uint32_t guess : {200u, 2000000u}) {   // far too small, far too large
        render::lgh::LghCapacity cap = render::lgh::estimate_capacity(20000, Accumulation::float32);
        cap.vertices = guess;
        auto storage = render::lgh::LghStorage::create(ctx(), cap);
        ASSERT_TRUE(storage.ok());
        auto run = runner.build(bufs->vpls, bufs->count, 20000, *storage, params());
        ASSERT_TRUE(run.ok()) << run.error().message;
        EXPECT_EQ(run->attempts, 2) << guess;
        EXPECT_EQ(run->header.overflow, 0u);
        EXPECT_GE(storage->capacity().vertices, run->header.vertices);
        EXPECT_LT(storage->capacity().vertices, 2 * run->header.vertices + 2048);
        auto lights = storage->read_lights(ctx(), run->header);
        auto keys = storage->read_keys(ctx(), run->header);
        ASSERT_TRUE(lights.ok() && keys.ok());
        EXPECT_EQ(lgh_test::check_invariants(vpls, 20000, run->header, *lights, *keys), "");
    }
}

TEST_F(LghGpu, ReadsOnlyTheSlotsTheCountWordNames) {
    const auto vpls = render::lgh::synthetic_room_vpls(10000, 8);
    build_and_compare(vpls, Accumulation::float32, 1e-4, 10000, 6000);
    EXPECT_EQ(last_.header.vpl_count, 6000u);
    EXPECT_EQ(last_.header.valid_vpls, 6000u);
}

TEST_F(LghGpu, InvalidVplsAreIgnoredAndCounted) {
    auto vpls = render::lgh::synthetic_room_vpls(10000, 9);
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    vpls[10].position.x = nan;
    vpls[20].position.y = inf;
    vpls[30].flux.y = -1.0f;
    vpls[40].flux.z = nan;
    vpls[50].flux.x = inf;
    build_and_compare(vpls, Accumulation::float32, 1e-4);
    EXPECT_EQ(last_.header.invalid_vpls, 5u);
    EXPECT_EQ(last_.header.valid_vpls, 9995u);
}

TEST_F(LghGpu, VolumeOfVplsIsTheWorstCaseForSparseStorage) {
    const auto vpls = render::lgh::synthetic_volume_vpls(30000, 10, {-2, -1, 0}, {2, 1, 3});
    build_and_compare(vpls, Accumulation::float32, 1e-4);
    build_and_compare(vpls, Accumulation::fixed64, 0.0);
}

// Loop-cap safety at the largest size the tests build: 1M VPLs in a room plus 200k at one point, so cells
// hold far more VPLs than llvmpipe's 65,535 loop iterations per invocation: the heavy-cell chunks must keep
// every loop bounded and the result exact.
TEST_F(LghGpu, LargestBuildWithHeavyCellsMatchesTheMirror) {
    auto vpls = render::lgh::synthetic_room_vpls(1000000, 11);
    shared::Vpl spot = vpls[123];
    vpls.resize(1200000, spot);
    build_and_compare(vpls, Accumulation::float32, 1e-4);
    EXPECT_EQ(last_.header.levels, 8u);
    EXPECT_GT(last_.header.heavy_vertices, 0u);
    EXPECT_GT(last_.header.heavy_chunks, 200000u / 1024u);
    std::printf("1.2M VPLs: %u cells, %u vertices, %u lights, %u heavy cells in %u chunks\n", last_.header.cells,
                last_.header.vertices, last_.header.lights, last_.header.heavy_vertices, last_.header.heavy_chunks);
}

// Frame 2 of a renderer whose VPLs did not change: the LGH is imported, no build pass runs, the storage is
// untouched, and a pass can read the grid lights; the stats say it was not rebuilt.
TEST_F(LghGpu, UnchangedVplsImportTheLghInsteadOfRebuilding) {
    const auto vpls = render::lgh::synthetic_room_vpls(5000, 12);
    auto bufs = render::lgh::upload_vpls(ctx(), vpls, 5000, 5000);
    ASSERT_TRUE(bufs.ok());
    auto& pipes = test::pipeline_cache(ctx());
    render::lgh::LghRunner runner(ctx(), pipes);
    render::lgh::LghStorage storage;
    auto built = runner.build(bufs->vpls, bufs->count, 5000, storage, params());
    ASSERT_TRUE(built.ok()) << built.error().message;
    ASSERT_TRUE(storage.built());
    auto before = storage.read_lights(ctx(), built->header);
    ASSERT_TRUE(before.ok());
    const render::lgh::LghStats s1 = render::lgh::lgh_stats(built->header, built->timings, true, storage.bytes());
    EXPECT_TRUE(s1.rebuilt);
    EXPECT_GT(s1.build_ms, 0.0);
    EXPECT_EQ(s1.per_level.size(), built->header.levels);
    EXPECT_EQ(s1.passes.size(), render::lgh::lgh_pass_names(BuildMode::gather, storage.capacity().max_levels).size());

    render::graph::FrameGraph g(1, 1);
    const render::lgh::LghHandles h = render::lgh::import_lgh(g, storage);
    EXPECT_FALSE(h.rebuilt);
    // A consumer: copies the first grid light into a readback buffer.
    auto out = render::vk::Buffer::create(ctx(), {sizeof(shared::GridLight), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                                  render::vk::MemoryUsage::readback, "out"});
    ASSERT_TRUE(out.ok());
    render::graph::ImportedBuffer io{out->handle(), out->size()};
    const auto ho = g.import_buffer("out", io);
    struct Data {
        render::graph::BufferHandle lights, out;
    };
    const VkBuffer out_buf = out->handle(), lights_buf = storage.lights().handle();
    const Data& cd = g.add_pass<Data>(
        "consumer",
        [&](render::graph::Builder& b, Data& d) {
            d.lights = b.read(h.lights, render::graph::Access::transfer_src);
            d.out = b.write(ho, render::graph::Access::transfer_dst);
        },
        [=](render::graph::PassContext& pc, const Data&) {
            VkBufferCopy region{0, 0, sizeof(shared::GridLight)};
            vkCmdCopyBuffer(pc.command_buffer(), lights_buf, out_buf, 1, &region);
        });
    g.export_resource(cd.out);
    {
        auto st = g.compile();
        ASSERT_TRUE(st.ok()) << st.error().message;
    }
    for (const auto& p : g.plan().passes) EXPECT_EQ(p.name.rfind("lgh-", 0), std::string::npos) << p.name;
    render::graph::VulkanBackend backend(ctx());
    auto ex = backend.execute(g);
    ASSERT_TRUE(ex.ok()) << ex.error().message;
    storage.end_frame(g, false);
    auto after = storage.read_lights(ctx(), built->header);
    ASSERT_TRUE(after.ok());
    ASSERT_EQ(after->size(), before->size());
    EXPECT_EQ(std::memcmp(after->data(), before->data(), before->size() * sizeof(shared::GridLight)), 0);
    shared::GridLight first{};
    ASSERT_TRUE(render::vk::download(ctx(), *out, &first, sizeof(first)).ok());
    EXPECT_EQ(std::memcmp(&first, before->data(), sizeof(first)), 0);
    auto h2 = storage.read_header(ctx());
    ASSERT_TRUE(h2.ok());
    const render::lgh::LghStats s2 = render::lgh::lgh_stats(*h2, ex->timings, false);
    EXPECT_FALSE(s2.rebuilt);
    EXPECT_EQ(s2.build_ms, 0.0);
    EXPECT_EQ(s2.lights, s1.lights);
    std::map<std::string, double> counters;
    s2.add_counters(counters);
    EXPECT_EQ(counters.at("lgh.lights"), double(s1.lights));
    EXPECT_EQ(counters.at("lgh.level1.spacing"), double(built->header.level[0].spacing));
}

}  // namespace
