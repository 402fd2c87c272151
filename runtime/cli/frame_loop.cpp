#include "runtime/cli/frame_loop.h"

#include "runtime/scene/terrain.h"

#include "render/cpu/cpu_renderer.h"
#include "render/gpu_renderer.h"
#include "render/vk/context.h"
#include "runtime/scene/animation.h"
#include "runtime/scene/scene_file.h"

namespace cli {

FrameLoop::~FrameLoop() = default;

rt::Result<std::unique_ptr<FrameLoop>> FrameLoop::create(const FrameLoopOptions& options) {
    std::unique_ptr<FrameLoop> loop(new FrameLoop());
    loop->options_ = options;
    GL_TRY_ASSIGN(loop->scene_, rt::load_scene(options.scene));
    FrameLoop* self = loop.get();
    loop->schedule_.add(ecs::Phase::update, "animate", rt::animate);
    loop->schedule_.add(ecs::Phase::update, "animate-terrain", rt::terrain_animation_system(loop->scene_));
    loop->schedule_.add(ecs::Phase::extract, "extract-snapshot", [self](ecs::Registry&, const ecs::FrameContext&) {
        self->extracted_ = self->extractor_.extract(self->scene_, self->request_);
    });
    if (options.backend == Backend::gpu) {
        render::vk::ContextOptions co;
        co.validation = options.validation;
        co.sync_validation = options.validation && options.sync_validation;
        GL_TRY_ASSIGN(loop->ctx_, render::vk::Context::create(co));
        GL_TRY_ASSIGN(loop->gpu_, render::GpuRenderer::create(*loop->ctx_));
    } else {
        loop->cpu_ = std::make_unique<render::cpu::CpuRenderer>();
    }
    return loop;
}

rt::Result<render::FrameSnapshot> FrameLoop::advance(uint64_t index) {
    const double dt = scene_.frame_seconds;
    const ecs::FrameContext fc{index, index ? dt : 0.0, double(index) * dt};
    request_.width = options_.width;
    request_.height = options_.height;
    request_.frame = index;
    request_.time = fc.time;
    request_.overrides = options_.settings;
    schedule_.run(ecs::Phase::update, scene_.registry, fc);
    schedule_.run(ecs::Phase::extract, scene_.registry, fc);
    return std::move(extracted_);
}

rt::Result<render::FrameOutputs> FrameLoop::render_frame(uint64_t index, const render::FrameRequest& request) {
    GL_TRY_ASSIGN(last_, advance(index));
    if (gpu_) return gpu_->render(last_, request);
    return cpu_->render(last_, request);
}

rt::Result<std::string> FrameLoop::plan_frame(uint64_t index) {
    if (!gpu_) return rt::Error{"the frame plan exists on the GPU backend only"};
    GL_TRY_ASSIGN(last_, advance(index));
    return gpu_->plan(last_);
}

std::string FrameLoop::device_description() const {
    return ctx_ ? ctx_->info().describe() : std::string("cpu (Embree, TBB)");
}

const render::vk::DeviceInfo* FrameLoop::device_info() const { return ctx_ ? &ctx_->info() : nullptr; }

int FrameLoop::validation_messages() const {
    return ctx_ ? ctx_->validation_errors() + ctx_->validation_warnings() : 0;
}

}  // namespace cli
