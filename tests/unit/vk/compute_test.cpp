#include <gtest/gtest.h>

#include <random>

#include "render/vk/buffer.h"
#include "render/vk/cmd.h"
#include "render/vk/pipeline.h"
#include "tests/support/gpu_test.h"

namespace {

using test::GpuTest;
using namespace render::vk;

struct AddPush {
    float scale;
    uint32_t count;
};

rt::Result<std::vector<float>> run_add(Context& ctx, const std::vector<float>& a, const std::vector<float>& b,
                                       float scale) {
    const VkDeviceSize bytes = a.size() * sizeof(float);
    GL_TRY_ASSIGN(Buffer ba, create_buffer_with_data(ctx, {0, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::gpu, "a"},
                                                     a.data(), bytes));
    GL_TRY_ASSIGN(Buffer bb, create_buffer_with_data(ctx, {0, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::gpu, "b"},
                                                     b.data(), bytes));
    GL_TRY_ASSIGN(Buffer out, Buffer::create(ctx, {bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::gpu, "out"}));
    GL_TRY_ASSIGN(Pipeline p, Pipeline::create_compute(ctx, {"test/add.comp"}));
    GL_TRY(ctx.submit([&](VkCommandBuffer vc) {
        Cmd cmd(ctx, vc);
        cmd.bind(p);
        cmd.bindings(Bindings().buffer(0, ba).buffer(1, bb).buffer(2, out));
        cmd.push(AddPush{scale, static_cast<uint32_t>(a.size())});
        cmd.dispatch_linear(a.size());
        cmd.memory_barrier(VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                           VK_PIPELINE_STAGE_2_HOST_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                           VK_ACCESS_2_HOST_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
    }));
    return download_vector<float>(ctx, out, a.size());
}

TEST_F(GpuTest, ComputeDispatchGivesTheKnownResult) {
    const size_t n = 100003;  // not a multiple of the workgroup size
    std::vector<float> a(n), b(n);
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> d(-100.0f, 100.0f);
    for (size_t i = 0; i < n; ++i) { a[i] = d(rng); b[i] = d(rng); }
    auto r = run_add(ctx(), a, b, 0.25f);
    ASSERT_TRUE(r.ok()) << r.error().message;
    for (size_t i = 0; i < n; ++i) ASSERT_EQ((*r)[i], a[i] + b[i] * 0.25f) << "at " << i;
}

TEST_F(GpuTest, LinearDispatchCoversMoreThanTheWorkgroupCountLimit) {
    // 65535 workgroups of 64 threads are 4,194,240 threads: more forces the 2D fold. Three rows of it, so that a
    // shader that computed the linear index with a wrong workgroup size (rows overlapping instead of following each
    // other: threads past 65 x 65535 never run) fails here.
    const size_t n = 65535ull * 64 * 2 + 1000;
    std::vector<float> a(n), b(n, 1.0f);
    for (size_t i = 0; i < n; ++i) a[i] = static_cast<float>(i % 4096);
    auto r = run_add(ctx(), a, b, 2.0f);
    ASSERT_TRUE(r.ok()) << r.error().message;
    for (size_t i = 0; i < n; ++i) ASSERT_EQ((*r)[i], a[i] + 2.0f) << "at " << i;
}

TEST_F(GpuTest, MissingShaderIsAnError) {
    auto r = Pipeline::create_compute(ctx(), {"no/such.comp"});
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("no/such.comp"), std::string::npos);
}

TEST_F(GpuTest, ReflectionFindsBindingsAndPushConstants) {
    auto p = Pipeline::create_compute(ctx(), {"test/add.comp"});
    ASSERT_TRUE(p.ok()) << p.error().message;
    ASSERT_EQ(p->bindings().size(), 3u);
    for (uint32_t i = 0; i < 3; ++i) {
        EXPECT_EQ(p->bindings()[i].binding, i);
        EXPECT_EQ(p->bindings()[i].type, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
    }
    EXPECT_EQ(p->push_constant_size(), sizeof(AddPush));
    EXPECT_EQ(p->local_size()[0], 64u);
}

}  // namespace
