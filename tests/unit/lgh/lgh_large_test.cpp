// The LGH build past the sizes where its dispatches and scans change shape, validation layer on:
// - builds of more than 65 x 65,535 = 4.26M VPLs: every per-VPL pass is a 1D range folded into a 2D grid of at
//   most 65,535 x N workgroups (Cmd::dispatch_linear); the keys of the radix sort and a whole build at 4.6M VPLs
//   against the CPU (the 10M build once stopped at "heavy-cell queue overflowed": the shaders declared their
//   workgroup size after including linear_invocation_index(), which glslang then compiled with a size of 1, so
//   the y rows skipped 63 of every 64 elements and the sort saw keys of 0);
// - the exclusive prefix sum (Recorder::scan; shaders/lgh/scan_*.comp) with one block level (<= 2048 values), two
//   (<= 2048^2 = 4.19M) and three (a 10M-VPL build scans its 10M + 1 run flags), values and popcounts, in place
//   and not, against the CPU.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "render/lgh/gpu_steps.h"
#include "render/lgh/synthetic.h"
#include "render/vk/buffer.h"
#include "render/vk/cmd.h"
#include "tests/support/gpu_test.h"
#include "tests/unit/lgh/lgh_check.h"

namespace {

namespace vk = render::vk;
namespace lgh = render::lgh;

// Past the fold: 4.6M VPLs need 71,875 workgroups of 64, dispatched as 65,535 x 2.
constexpr uint32_t k_folded_vpls = 4600000;

class LghScan : public test::GpuTest {
protected:
    // Scans `values` on the GPU (popcount: of their set bits) and returns the first mismatch against the CPU's
    // exclusive scan ("" when all agree).
    std::string scan_and_compare(const std::vector<uint32_t>& values, bool popcount, bool in_place) {
        const uint64_t n = values.size();
        const uint32_t max_bins = lgh::sort_max_bins(ctx().info().limits.maxComputeSharedMemorySize);
        auto pl = lgh::fetch_pipelines(test::pipeline_cache(ctx()), lgh::Accumulation::float32, max_bins);
        if (!pl.ok()) return pl.error().message;
        auto header = vk::Buffer::create(ctx(), {sizeof(shared::LghHeader),
                                                 VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                                 vk::MemoryUsage::gpu, "scan.header"});
        auto src = vk::create_buffer_with_data(ctx(), {n * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUsage::gpu,
                                                       "scan.src"},
                                               values.data(), n * 4);
        auto dst = vk::Buffer::create(ctx(), {n * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUsage::gpu, "scan.dst"});
        auto scratch = vk::Buffer::create(ctx(), {lgh::scan_scratch_bytes(n), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                                  vk::MemoryUsage::gpu, "scan.scratch"});
        if (!header.ok() || !src.ok() || !dst.ok() || !scratch.ok()) return "buffer creation failed";
        const shared::LghHeader h{};
        if (auto st = vk::upload(ctx(), *header, &h, sizeof(h)); !st.ok()) return st.error().message;
        const VkDeviceAddress a_src = src->address(), a_dst = in_place ? a_src : dst->address();
        const VkDeviceAddress a_scratch = scratch->address();
        auto st = ctx().submit(
            [&](VkCommandBuffer cb) {
                vk::Cmd cmd(ctx(), cb);
                lgh::Recorder r(ctx(), cmd, header->handle());
                r.scan(*pl, a_src, a_dst, n, a_scratch, popcount);
            },
            "lgh scan test");
        if (!st.ok()) return st.error().message;
        auto out = vk::download_vector<uint32_t>(ctx(), in_place ? *src : *dst, n);
        if (!out.ok()) return out.error().message;
        uint32_t run = 0;
        for (uint64_t i = 0; i < n; ++i) {
            if ((*out)[i] != run)
                return rt::str("n = ", n, ": element ", i, " is ", (*out)[i], ", expected ", run);
            run += popcount ? uint32_t(__builtin_popcount(values[i])) : values[i];
        }
        return "";
    }
};

std::vector<uint32_t> random_values(uint64_t n, uint32_t max, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<uint32_t> d(0, max);
    std::vector<uint32_t> v(n);
    for (auto& x : v) x = d(rng);
    return v;
}

TEST_F(LghScan, OneAndTwoBlockLevelsMatchTheCpu) {
    for (const uint64_t n : {1ull, 7ull, 2048ull, 2049ull, 100000ull, 2048ull * 2048ull})
        EXPECT_EQ(scan_and_compare(random_values(n, 3, uint32_t(n)), false, false), "");
}

// Over 2048^2 values the block sums are themselves scanned in two levels (the run flags of a build of more than
// 4.19M VPLs, e.g. the 10M-VPL memory figure).
TEST_F(LghScan, ThreeBlockLevelsMatchTheCpu) {
    EXPECT_EQ(scan_and_compare(random_values(2048ull * 2048ull + 1, 1, 1), false, true), "");
    EXPECT_EQ(scan_and_compare(random_values(10000001ull, 1, 2), false, true), "");
}

TEST_F(LghScan, PopcountScanMatchesTheCpu) {
    EXPECT_EQ(scan_and_compare(random_values(300000, 0xffffffffu, 3), true, false), "");
}

class LghLarge : public test::GpuTest {};

// Bounds and the radix sort of 4.6M VPLs, recorded directly: the sorted keys equal the CPU's sort of the keys
// computed from the GPU's header, and the inverse permutation sends every VPL to a slot holding its key.
TEST_F(LghLarge, SortOfAFoldedDispatchMatchesTheCpu) {
    const uint32_t n = k_folded_vpls;
    const auto vpls = lgh::synthetic_room_vpls(n, 7);
    auto bufs = lgh::upload_vpls(ctx(), vpls, n, n);
    ASSERT_TRUE(bufs.ok()) << bufs.error().message;
    const lgh::LghParams p;
    auto storage = lgh::LghStorage::create(ctx(), lgh::estimate_capacity(n, p.accumulation));
    ASSERT_TRUE(storage.ok()) << storage.error().message;
    const uint32_t max_bins = lgh::sort_max_bins(ctx().info().limits.maxComputeSharedMemorySize);
    auto pl = lgh::fetch_pipelines(test::pipeline_cache(ctx()), p.accumulation, max_bins);
    ASSERT_TRUE(pl.ok()) << pl.error().message;
    const uint32_t max_x = ctx().info().limits.maxComputeWorkGroupCount[0];
    ASSERT_GT(uint64_t(n), 65ull * max_x) << "the test must fold its per-VPL dispatches";
    const lgh::Plan plan = lgh::make_plan(storage->capacity(), p, n, max_x, max_bins);
    auto scratch = vk::Buffer::create(ctx(), {plan.scratch.total, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                              vk::MemoryUsage::gpu, "sort.scratch"});
    ASSERT_TRUE(scratch.ok()) << scratch.error().message;
    const VkDeviceAddress s = scratch->address();
    auto st = ctx().submit(
        [&](VkCommandBuffer cb) {
            vk::Cmd cmd(ctx(), cb);
            lgh::Recorder r(ctx(), cmd, storage->header().handle());
            lgh::record_bounds(r, *pl, plan, bufs->vpls.address(), bufs->count.address(), s, p);
            lgh::record_sort(r, *pl, plan, bufs->vpls.address(), s);
            r.barrier();
        },
        "lgh sort test");
    ASSERT_TRUE(st.ok()) << st.error().message;
    auto h = storage->read_header(ctx());
    ASSERT_TRUE(h.ok()) << h.error().message;
    ASSERT_EQ(h->valid_vpls, n);
    auto sorted = vk::download_vector<uint32_t>(ctx(), *scratch, (plan.sorted_keys + uint64_t(n) * 4) / 4);
    auto dest = vk::download_vector<uint32_t>(ctx(), *scratch, (plan.dest + uint64_t(n) * 4) / 4);
    ASSERT_TRUE(sorted.ok() && dest.ok());
    const uint32_t* gk = sorted->data() + plan.sorted_keys / 4;
    const uint32_t* gd = dest->data() + plan.dest / 4;
    std::vector<uint32_t> cpu(n);
    for (uint32_t i = 0; i < n; ++i) {
        glm::vec3 f;
        cpu[i] = shared::lgh_cell_key(shared::lgh_locate(vpls[i].position, h->origin, h->inv_h1, h->level[0].res, f),
                                      h->level[0].res);
    }
    std::vector<uint32_t> cs = cpu;
    std::sort(cs.begin(), cs.end());
    uint32_t key_errors = 0, first_key_error = 0, dest_errors = 0, first_dest_error = 0;
    for (uint32_t i = 0; i < n; ++i) {
        if (gk[i] != cs[i] && key_errors++ == 0) first_key_error = i;
        if ((gd[i] >= n || gk[gd[i]] != cpu[i]) && dest_errors++ == 0) first_dest_error = i;
    }
    EXPECT_EQ(key_errors, 0u) << "first at sorted slot " << first_key_error << ": " << gk[first_key_error]
                              << ", expected " << cs[first_key_error];
    EXPECT_EQ(dest_errors, 0u) << "first at VPL " << first_dest_error;
}

// A whole build of 4.6M VPLs (9 levels): it completes (no heavy-cell queue overflow), occupies exactly the
// level-1 cells the CPU finds, and keeps the invariants (per-level energy, centres, spreads, level ranges).
TEST_F(LghLarge, BuildOfAFoldedDispatchKeepsTheInvariants) {
    const uint32_t n = k_folded_vpls;
    const auto vpls = lgh::synthetic_room_vpls(n, 7);
    lgh::LghParams p;
    p.min_root_size = 1e-2f;
    auto g = lgh_test::build_gpu(ctx(), vpls, p);
    ASSERT_TRUE(g.ok()) << g.error().message;
    const shared::LghHeader& h = g->header;
    EXPECT_EQ(h.overflow, 0u);
    EXPECT_EQ(h.levels, 9u);
    EXPECT_EQ(h.valid_vpls, n);
    std::vector<uint32_t> keys(n);
    for (uint32_t i = 0; i < n; ++i) {
        glm::vec3 f;
        keys[i] = shared::lgh_cell_key(shared::lgh_locate(vpls[i].position, h.origin, h.inv_h1, h.level[0].res, f),
                                       h.level[0].res);
    }
    std::sort(keys.begin(), keys.end());
    EXPECT_EQ(h.cells, uint32_t(std::unique(keys.begin(), keys.end()) - keys.begin()));
    EXPECT_EQ(lgh_test::check_invariants(vpls, n, h, g->lights, g->keys), "");
}

}  // namespace
