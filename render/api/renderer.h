// render::api::Renderer — the entry point for an engine that embeds gridlight. It renders an rt::Scene (an
// ecs::Registry plus the assets its components refer to) into a host image on a Vulkan 1.3 device:
//
//     auto renderer = render::api::Renderer::create();            // headless: its own instance and device
//     if (!renderer) return fail(renderer.error().message);
//     rt::Scene scene = render::api::make_arena();
//     ecs::Schedule schedule;
//     render::api::add_scene_systems(schedule, scene);            // + the engine's own update systems
//     for (uint64_t i = 0; i < frames; ++i) {
//         const ecs::FrameContext ctx{i, i ? dt : 0.0, i * dt};
//         schedule.run(ecs::Phase::update, scene.registry, ctx);
//         auto out = (*renderer)->render(scene, render::api::FrameInfo::from(ctx, 256, 256));
//         if (!out) return fail(out.error().message);
//         use(out->final, out->passes);                           // RGBA float pixels, per-pass GPU ms
//     }
//
// Each render() extracts an immutable snapshot of the registry (the extract phase; it only reads it), then runs
// the frame graph and waits for it: the returned image and timings are complete. A Renderer follows one scene
// from frame to frame: it compares each snapshot with the previous one (unchanged VPLs and hierarchies are
// reused) and keeps the temporal filter's history. Rendering a different Scene object (told apart by address:
// a scene assigned over the old one needs reset()), or reset(), starts over as on a first frame (history
// dropped, everything rebuilt; the pipelines are built again too).
//
// Devices. create() makes its own render::vk::Context (instance, device, queue). create(context) renders on a
// Context the engine created (render/vk/context.h; ContextOptions carries the instance and device extensions it
// needs, e.g. for a swapchain) and shares with its own rendering: the engine then uses context.device() and
// context.queue(). Adopting a VkDevice the engine created on its own is not supported: gridlight needs the
// Vulkan 1.3 features and extensions its Context enables (context.h), and the Context owns its device.
//
// Errors are values (rt::Error with a message that names the scene, field, pass or resource); nothing throws.
// A Renderer is not thread-safe: call it from one thread at a time. Process-wide settings: process.h.
#pragma once
#include <memory>
#include <string>
#include <string_view>

#include "render/api/frame.h"
#include "runtime/error.h"
#include "runtime/settings.h"

namespace rt {
struct Scene;
}
namespace render::vk {
class Context;
}

namespace render::api {

struct RendererOptions {
    // Settings (DESIGN.md §12, rt::setting_table()) applied over each scene's own settings every frame.
    rt::Settings settings;
    // Headless create() only: the Context it makes.
    std::string app_name = "gridlight";
    std::string device_filter;       // substring of the device name or "#N"; empty = GRIDLIGHT_DEVICE, else the best
    bool validation = false;         // VK_LAYER_KHRONOS_validation; messages are counted (validation_messages())
    bool sync_validation = false;    // and synchronization validation (needs `validation`)
};

class Renderer {
public:
    // Headless: creates its own Vulkan instance, device and queue.
    static rt::Result<std::unique_ptr<Renderer>> create(const RendererOptions& options = {});
    // On an engine-supplied Context, which must outlive the Renderer. The Context's validation options apply.
    static rt::Result<std::unique_ptr<Renderer>> create(vk::Context& context, const RendererOptions& options = {});
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Renders `scene` as it is now (after this frame's update systems ran) and returns the final linear
    // radiance image, the stage outputs `request.exports` names, per-pass GPU timings, counters and the plan.
    // Errors: an empty or too large size, a non-finite time, a scene without a usable camera, meshes or
    // emitters the renderer cannot hold, an unknown stage name, a setting the GPU path cannot render.
    rt::Result<FrameOutputs> render(const rt::Scene& scene, const FrameInfo& frame, const FrameRequest& request = {});
    // The compiled frame graph `render` would run for this frame, as text; renders nothing, but counts as
    // the scene's next frame for change tracking.
    rt::Result<std::string> plan(const rt::Scene& scene, const FrameInfo& frame);

    // The settings applied over the scene's. set() checks the key and value against the table.
    const rt::Settings& settings() const;
    rt::Status set(std::string_view key, std::string_view value);
    void set_settings(const rt::Settings& settings);

    // Forget the previous frames: the next one rebuilds everything and has no history (a camera cut).
    rt::Status reset();

    vk::Context& context();
    // "llvmpipe (LLVM 15.0.6, 256 bits), llvmpipe Mesa 22.3.6 (LLVM 15.0.6)"
    std::string device_description() const;
    // Validation-layer warnings and errors so far (0 without validation).
    int validation_messages() const;

    struct Impl;

private:
    explicit Renderer(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace render::api
