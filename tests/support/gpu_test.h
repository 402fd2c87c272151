// GPU test fixture: one Vulkan context per test binary with the Khronos validation layer and
// synchronization validation on. Every test fails if the layer reported any warning or error while it ran.
#pragma once
#include <gtest/gtest.h>

#include "render/vk/context.h"

namespace render::passes {
class PipelineCache;
}

namespace test {

// One pipeline cache per test binary for tests that run passes or the LGH runner directly (pipelines compile once).
render::passes::PipelineCache& pipeline_cache(render::vk::Context& ctx);

class GpuTest : public ::testing::Test {
public:
    // The shared context; creation failure fails the test (it is never skipped).
    static render::vk::Context* shared_context();

protected:
    void SetUp() override;
    void TearDown() override;
    render::vk::Context& ctx() { return *ctx_; }

    // For tests that provoke validation messages on purpose: the messages seen so far, then cleared.
    std::vector<std::string> take_validation_messages();

private:
    render::vk::Context* ctx_ = nullptr;
};

}  // namespace test
