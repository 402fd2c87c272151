#include "runtime/cli/frame_loop.h"

#include "ecs/components/vpl_emitter.h"
#include "render/vpl_plan.h"
#include "runtime/scene/scene_limits.h"
#include "runtime/scene/terrain.h"

#include "render/cpu/cpu_renderer.h"
#include "render/gpu_renderer.h"
#include "render/vk/context.h"
#include "runtime/scene/animation.h"
#include "runtime/scene/scene_file.h"

namespace cli {

namespace {

static_assert(rt::k_max_vpl_bounces == render::k_max_vpl_bounces, "scene files accept the bounces the renderer traces");

// The scene's VPL emitters under the effective settings, planned as the renderer will plan them, so that a
// budget the renderer cannot hold (or a bounce count it cannot trace) fails before any device work or output,
// naming the scene, the emitter and the fields.
rt::Status check_vpl_budget(const rt::Scene& scene, const rt::Settings& overrides) {
    render::FrameSnapshot snap;
    snap.settings = scene.settings;
    snap.settings.merge(overrides);
    const ecs::Registry& r = scene.registry;
    auto name_of = [&](ecs::Entity e) {
        const rt::Name* n = r.try_get<rt::Name>(e);
        return n ? rt::str("'", n->value, "'") : rt::str("entity ", ecs::to_index(e));
    };
    ecs::Entity largest = ecs::null;
    uint64_t largest_slots = 0;
    for (auto [e, em] : r.view<ecs::VplEmitter>().each()) {
        if (!em.enabled) continue;
        if (em.max_bounces < 1 || em.max_bounces > render::k_max_vpl_bounces)
            return rt::Error{rt::str(scene.name, ": light ", name_of(e), ": vpl_emitter.max_bounces ", em.max_bounces,
                                     " is out of range [1, ", render::k_max_vpl_bounces, "]")};
        render::EmitterSnapshot es;
        es.path_budget = em.path_budget;
        es.max_bounces = em.max_bounces;
        es.seed = em.seed;
        es.entity = e;
        snap.emitters.push_back(es);
        const uint64_t slots = uint64_t(em.path_budget) * em.max_bounces;
        if (largest == ecs::null || slots > largest_slots) { largest = e; largest_slots = slots; }
    }
    if (snap.emitters.empty()) return {};
    auto plan = render::plan_vpl_paths(snap);
    if (plan) return {};
    const long long target = snap.settings.integer("vpl.count");
    return rt::Error{rt::str(scene.name, ": ", snap.emitters.size(), " VPL emitter(s), the largest light ", name_of(largest),
                             " with vpl_emitter.paths ", r.get<ecs::VplEmitter>(largest).path_budget, " x max_bounces ",
                             r.get<ecs::VplEmitter>(largest).max_bounces,
                             target > 0 ? rt::str(", scaled to setting vpl.count = ", target) : std::string(), ": ",
                             plan.error().message)};
}

}  // namespace

FrameLoop::~FrameLoop() = default;

rt::Result<std::unique_ptr<FrameLoop>> FrameLoop::create(const FrameLoopOptions& options) {
    std::unique_ptr<FrameLoop> loop(new FrameLoop());
    loop->options_ = options;
    GL_TRY_ASSIGN(loop->scene_, rt::load_scene(options.scene, options.settings));   // arena.* shape the arena
    GL_TRY(check_vpl_budget(loop->scene_, options.settings));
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
