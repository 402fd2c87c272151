#include "render/api/renderer.h"

#include <cmath>
#include <utility>

#include "render/gpu_renderer.h"
#include "render/snapshot/extract.h"
#include "render/vk/context.h"
#include "runtime/scene/scene.h"

namespace render::api {

struct Renderer::Impl {
    std::unique_ptr<vk::Context> owned;   // headless only
    vk::Context* ctx = nullptr;
    std::unique_ptr<GpuRenderer> gpu;
    rt::Settings settings;
    Extractor extractor;
    const rt::Scene* last_scene = nullptr;
    uint64_t frames_rendered = 0;   // by `gpu` since it was created

    // A first frame again: no change tracking, no temporal history, no cached VPLs or hierarchy.
    rt::Status restart() {
        last_scene = nullptr;
        extractor = Extractor{};
        if (frames_rendered == 0) return {};
        gpu.reset();
        GL_TRY_ASSIGN(gpu, GpuRenderer::create(*ctx));
        frames_rendered = 0;
        return {};
    }

    rt::Status check(const rt::Scene& scene, const FrameInfo& frame) const {
        const uint32_t max_dim = ctx->info().limits.maxImageDimension2D;
        if (frame.width <= 0 || frame.height <= 0)
            return rt::Error{rt::str(scene.name, ": frame ", frame.index, ": output size ", frame.width, "x",
                                     frame.height, " is empty")};
        if (uint32_t(frame.width) > max_dim || uint32_t(frame.height) > max_dim)
            return rt::Error{rt::str(scene.name, ": frame ", frame.index, ": output size ", frame.width, "x",
                                     frame.height, " exceeds the device's maxImageDimension2D ", max_dim)};
        if (!std::isfinite(frame.time))
            return rt::Error{rt::str(scene.name, ": frame ", frame.index, ": time ", frame.time, " is not finite")};
        return {};
    }

    rt::Result<FrameSnapshot> extract(const rt::Scene& scene, const FrameInfo& frame) {
        GL_TRY(check(scene, frame));
        if (last_scene != &scene) {
            GL_TRY(restart());
            last_scene = &scene;
        }
        ExtractRequest req;
        req.width = frame.width;
        req.height = frame.height;
        req.frame = frame.index;
        req.time = frame.time;
        req.overrides = settings;
        return extractor.extract(scene, req);
    }
};

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::~Renderer() = default;

rt::Result<std::unique_ptr<Renderer>> Renderer::create(const RendererOptions& options) {
    vk::ContextOptions co;
    co.app_name = options.app_name;
    co.device_filter = options.device_filter;
    co.validation = options.validation;
    co.sync_validation = options.validation && options.sync_validation;
    GL_TRY_ASSIGN(std::unique_ptr<vk::Context> ctx, vk::Context::create(co));
    vk::Context& ref = *ctx;
    GL_TRY_ASSIGN(std::unique_ptr<Renderer> r, create(ref, options));
    r->impl_->owned = std::move(ctx);
    return r;
}

rt::Result<std::unique_ptr<Renderer>> Renderer::create(vk::Context& context, const RendererOptions& options) {
    auto impl = std::make_unique<Impl>();
    impl->ctx = &context;
    impl->settings = options.settings;
    GL_TRY_ASSIGN(impl->gpu, GpuRenderer::create(context));
    return std::unique_ptr<Renderer>(new Renderer(std::move(impl)));
}

rt::Result<FrameOutputs> Renderer::render(const rt::Scene& scene, const FrameInfo& frame, const FrameRequest& request) {
    if (!impl_->gpu) return rt::Error{"render::api::Renderer: no GPU renderer (an earlier reset failed)"};
    GL_TRY_ASSIGN(FrameSnapshot snap, impl_->extract(scene, frame));
    ++impl_->frames_rendered;
    return impl_->gpu->render(snap, request);
}

rt::Result<std::string> Renderer::plan(const rt::Scene& scene, const FrameInfo& frame) {
    if (!impl_->gpu) return rt::Error{"render::api::Renderer: no GPU renderer (an earlier reset failed)"};
    GL_TRY_ASSIGN(FrameSnapshot snap, impl_->extract(scene, frame));
    ++impl_->frames_rendered;
    return impl_->gpu->plan(snap);
}

const rt::Settings& Renderer::settings() const { return impl_->settings; }

rt::Status Renderer::set(std::string_view key, std::string_view value) {
    return impl_->settings.set(key, value, "render::api::Renderer::set");
}

void Renderer::set_settings(const rt::Settings& settings) { impl_->settings = settings; }

rt::Status Renderer::reset() { return impl_->restart(); }

vk::Context& Renderer::context() { return *impl_->ctx; }

std::string Renderer::device_description() const { return impl_->ctx->info().describe(); }

int Renderer::validation_messages() const {
    return impl_->ctx->validation_errors() + impl_->ctx->validation_warnings();
}

}  // namespace render::api
