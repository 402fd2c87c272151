#include "tests/support/gpu_test.h"

#include <memory>

#include "render/passes/pipeline_cache.h"

namespace test {

render::passes::PipelineCache& pipeline_cache(render::vk::Context& ctx) {
    static std::unique_ptr<render::passes::PipelineCache> cache;
    static render::vk::Context* owner = nullptr;
    if (!cache || owner != &ctx) {
        cache = std::make_unique<render::passes::PipelineCache>(ctx);
        owner = &ctx;
    }
    return *cache;
}

namespace {

struct SharedContext {
    std::unique_ptr<render::vk::Context> ctx;
    std::string error;
    bool tried = false;
};

SharedContext& shared() {
    static SharedContext s;
    return s;
}

}  // namespace

render::vk::Context* GpuTest::shared_context() {
    SharedContext& s = shared();
    if (!s.tried) {
        s.tried = true;
        render::vk::ContextOptions opt;
        opt.app_name = "gridlight-tests";
        opt.validation = true;
        opt.sync_validation = true;
        auto r = render::vk::Context::create(opt);
        if (r) s.ctx = std::move(*r);
        else s.error = r.error().message;
    }
    return s.ctx.get();
}

void GpuTest::SetUp() {
    ctx_ = shared_context();
    ASSERT_NE(ctx_, nullptr) << "Vulkan context with validation: " << shared().error;
    ctx_->clear_validation_messages();
}

void GpuTest::TearDown() {
    if (!ctx_) return;
    auto messages = ctx_->validation_messages();
    EXPECT_EQ(ctx_->validation_errors(), 0) << "the validation layer reported errors";
    EXPECT_EQ(ctx_->validation_warnings(), 0) << "the validation layer reported warnings";
    for (const auto& m : messages) ADD_FAILURE() << m;
    ctx_->clear_validation_messages();
}

std::vector<std::string> GpuTest::take_validation_messages() {
    auto m = ctx_->validation_messages();
    ctx_->clear_validation_messages();
    return m;
}

}  // namespace test
