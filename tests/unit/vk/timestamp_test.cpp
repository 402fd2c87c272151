#include <gtest/gtest.h>

#include "render/vk/buffer.h"
#include "render/vk/cmd.h"
#include "render/vk/pipeline.h"
#include "render/vk/timestamps.h"
#include "tests/support/gpu_test.h"

namespace {

using test::GpuTest;
using namespace render::vk;

// A plausibility bound (the timestamps are nanoseconds, not ticks): the 8 dispatches take ≈1 s on lavapipe here,
// but 13-18 s in an ASan build on the same (loaded) machine, measured 2026-12-14: lavapipe is not instrumented,
// but it runs on ASan's runtime (its allocator ignores the mallopt tuning, see PLATFORM.md).
#if defined(__SANITIZE_ADDRESS__)
constexpr double max_work_ns = 100e9;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr double max_work_ns = 100e9;
#else
constexpr double max_work_ns = 10e9;
#endif
#else
constexpr double max_work_ns = 10e9;
#endif

TEST_F(GpuTest, TimestampsAreMonotonicAndMeasureWork) {
    auto ts = TimestampQueries::create(ctx(), 8);
    ASSERT_TRUE(ts.ok()) << ts.error().message;
    const uint32_t n = 1 << 20;
    auto a = Buffer::create(ctx(), {n * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::gpu, "a"});
    auto out = Buffer::create(ctx(), {n * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::gpu, "out"});
    auto p = Pipeline::create_compute(ctx(), {"test/add.comp"});
    ASSERT_TRUE(a.ok() && out.ok() && p.ok());
    struct { float s; uint32_t c; } push{1.0f, n};
    uint32_t t0 = 0, t1 = 0, t2 = 0;
    auto st = ctx().submit([&](VkCommandBuffer vc) {
        Cmd cmd(ctx(), vc);
        cmd.fill_buffer(a->handle(), 0);
        cmd.memory_barrier(VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                           VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
        t0 = ts->write(vc);
        cmd.bind(*p);
        cmd.bindings(Bindings().buffer(0, *a).buffer(1, *a).buffer(2, *out));
        cmd.push(push);
        for (int i = 0; i < 8; ++i) {
            if (i > 0)
                cmd.memory_barrier(VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                                   VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
            cmd.dispatch_linear(n);
        }
        t1 = ts->write(vc);
        t2 = ts->write(vc);
    });
    ASSERT_TRUE(st.ok()) << st.error().message;
    auto ns = ts->resolve_ns();
    ASSERT_TRUE(ns.ok()) << ns.error().message;
    ASSERT_EQ(ns->size(), 3u);
    const double work = (*ns)[t1] - (*ns)[t0], empty = (*ns)[t2] - (*ns)[t1];
    EXPECT_GT(work, 0.0);
    EXPECT_GE(empty, 0.0);
    EXPECT_LT(work, max_work_ns) << "8 dispatches of 1M threads took over " << max_work_ns * 1e-9 << " s";
    EXPECT_GT(work, empty) << "real work should take longer than no work";
}

}  // namespace
