// Rendering through the public API (render/api/) is rendering through the internal frame loop: the same scene,
// settings and frames give bit-identical final images, stage outputs, passes, counters and plans as
// cli::FrameLoop (what `gridlight render` runs), on an engine-supplied Context and headless alike; a second
// scene or reset() starts over exactly as a fresh renderer.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "render/api/gridlight.h"
#include "render/vk/context.h"
#include "runtime/cli/frame_loop.h"
#include "tests/support/gpu_test.h"

namespace {

constexpr int k_size = 16;

using Frames = std::vector<render::api::FrameOutputs>;

rt::Settings settings_of(std::initializer_list<const char*> assignments) {
    rt::Settings s;
    for (const char* a : assignments) {
        const rt::Status st = s.set_assignment(a);
        EXPECT_TRUE(st.ok()) << a;
    }
    return s;
}

// `frames` frames of a scene through the internal loop, on its own validated context.
rt::Result<Frames> frame_loop_frames(const std::string& scene, int frames, const rt::Settings& settings,
                                     const render::FrameRequest& request) {
    cli::FrameLoopOptions o;
    o.scene = scene;
    o.width = o.height = k_size;
    o.frames = frames;
    o.settings = settings;
    o.validation = true;
    o.sync_validation = true;
    GL_TRY_ASSIGN(auto loop, cli::FrameLoop::create(o));
    Frames out;
    for (int i = 0; i < frames; ++i) {
        GL_TRY_ASSIGN(auto f, loop->render_frame(uint64_t(i), request));
        out.push_back(std::move(f));
    }
    if (loop->validation_messages() != 0)
        return rt::Error{rt::str("the frame loop's context reported ", loop->validation_messages(), " validation messages")};
    return out;
}

// The same frames the way an engine drives the API: its schedule advances the scene, then render().
rt::Result<Frames> api_frames(render::api::Renderer& renderer, render::api::Scene& scene, int frames,
                              const render::FrameRequest& request) {
    ecs::Schedule schedule;
    render::api::add_scene_systems(schedule, scene);
    Frames out;
    for (int i = 0; i < frames; ++i) {
        const ecs::FrameContext ctx{uint64_t(i), i ? scene.frame_seconds : 0.0, double(i) * scene.frame_seconds};
        schedule.run(ecs::Phase::update, scene.registry, ctx);
        GL_TRY_ASSIGN(auto f, renderer.render(scene, render::api::FrameInfo::from(ctx, k_size, k_size), request));
        out.push_back(std::move(f));
    }
    return out;
}

void expect_same_image(const rt::Image& a, const rt::Image& b, const std::string& what) {
    ASSERT_EQ(a.width, b.width) << what;
    ASSERT_EQ(a.height, b.height) << what;
    ASSERT_EQ(a.rgba.size(), b.rgba.size()) << what;
    ASSERT_FALSE(a.rgba.empty()) << what;
    for (size_t i = 0; i < a.rgba.size(); ++i)
        if (std::memcmp(&a.rgba[i], &b.rgba[i], sizeof(float)) != 0) {
            ADD_FAILURE() << what << ": pixel " << i / 4 << " channel " << i % 4 << ": " << a.rgba[i] << " vs "
                          << b.rgba[i];
            return;
        }
}

std::vector<std::string> pass_names(const render::api::FrameOutputs& f) {
    std::vector<std::string> n;
    for (const auto& p : f.passes) n.push_back(p.name);
    return n;
}

// The counters without the CPU/GPU times among them ("lgh.build_ms", ...), which vary run to run, and without
// the device memory that other users of the context hold (memory.*.resident and the frame's total with them).
std::map<std::string, double> untimed(const std::map<std::string, double>& counters) {
    auto ends_with = [](const std::string& k, std::string_view end) {
        return k.size() >= end.size() && k.compare(k.size() - end.size(), end.size(), end) == 0;
    };
    std::map<std::string, double> out;
    for (const auto& [k, v] : counters)
        if (!ends_with(k, "_ms") && !ends_with(k, ".resident") && k != "memory.frame_mib") out.emplace(k, v);
    return out;
}

void expect_same_frames(const Frames& api, const Frames& ref) {
    ASSERT_EQ(api.size(), ref.size());
    for (size_t i = 0; i < api.size(); ++i) {
        const std::string f = rt::str("frame ", i);
        expect_same_image(api[i].final, ref[i].final, f + ": final");
        ASSERT_EQ(api[i].images.size(), ref[i].images.size()) << f;
        for (const auto& [name, image] : ref[i].images) {
            ASSERT_TRUE(api[i].images.count(name)) << f << ": stage " << name;
            expect_same_image(api[i].images.at(name), image, f + ": " + name);
        }
        ASSERT_EQ(api[i].buffers.size(), ref[i].buffers.size()) << f;
        for (const auto& [name, buffer] : ref[i].buffers) {
            ASSERT_TRUE(api[i].buffers.count(name)) << f << ": stage " << name;
            EXPECT_EQ(api[i].buffers.at(name).count, buffer.count) << f << ": " << name;
            EXPECT_TRUE(api[i].buffers.at(name).bytes == buffer.bytes) << f << ": " << name;
        }
        EXPECT_EQ(pass_names(api[i]), pass_names(ref[i])) << f;
        EXPECT_EQ(api[i].culled, ref[i].culled) << f;
        EXPECT_EQ(api[i].imported, ref[i].imported) << f;
        EXPECT_EQ(untimed(api[i].counters), untimed(ref[i].counters)) << f;
        EXPECT_EQ(api[i].plan, ref[i].plan) << f;
    }
}

class Api : public test::GpuTest {};

// cornell with the LGH (VPLs, hierarchy, splat, shadows), two frames: the second imports what did not change.
TEST_F(Api, CornellMatchesTheFrameLoopBitForBit) {
    const rt::Settings settings = settings_of({"vpl.count=2000"});
    render::FrameRequest request;
    request.exports = {"direct", "indirect", "vpls"};
    auto ref = frame_loop_frames("cornell", 2, settings, request);
    ASSERT_TRUE(ref.ok()) << ref.error().message;

    render::api::RendererOptions options;
    options.settings = settings;
    auto renderer = render::api::Renderer::create(ctx(), options);
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    auto scene = render::api::load_scene("cornell");
    ASSERT_TRUE(scene.ok()) << scene.error().message;
    auto api = api_frames(**renderer, *scene, 2, request);
    ASSERT_TRUE(api.ok()) << api.error().message;

    expect_same_frames(*api, *ref);
    // The comparison is not vacuous: the stages ran, the VPLs exist, the image has light in it, and the
    // second frame reused the hierarchy instead of rebuilding it.
    ASSERT_EQ((*api)[0].images.size(), 2u);
    EXPECT_GT((*api)[0].buffers.at("vpls").count, 0u);
    EXPECT_FALSE((*api)[0].passes.empty());
    double sum = 0.0;
    for (float v : (*api)[0].final.rgba) sum += std::isfinite(v) ? v : 1e30;
    EXPECT_GT(sum, 0.0);
    EXPECT_LT(sum, 1e29);
    EXPECT_FALSE((*api)[1].imported.empty());
    for (const auto& p : (*api)[0].passes) EXPECT_TRUE(std::isfinite(p.gpu_ms) && p.gpu_ms >= 0.0) << p.name;
}

// The arena: hundreds of moving point lights, a moving ball and a camera path, animated by the API's scene
// systems exactly as by the frame loop's.
TEST_F(Api, AnimatedArenaMatchesTheFrameLoopBitForBit) {
    const rt::Settings settings;
    const render::FrameRequest request;
    auto ref = frame_loop_frames("arena", 3, settings, request);
    ASSERT_TRUE(ref.ok()) << ref.error().message;
    auto renderer = render::api::Renderer::create(ctx());
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    render::api::Scene scene = render::api::make_arena(render::api::ArenaOptions{});
    auto api = api_frames(**renderer, scene, 3, request);
    ASSERT_TRUE(api.ok()) << api.error().message;
    expect_same_frames(*api, *ref);
    // The frames differ (things moved), so matching frame by frame means the animation is the same.
    EXPECT_NE((*api)[0].final.rgba, (*api)[2].final.rgba);
}

// A headless renderer (its own instance and device, validation on) renders what one on the shared context does.
TEST_F(Api, HeadlessRendererMatchesTheEngineSuppliedContext) {
    render::api::RendererOptions options;
    options.settings = settings_of({"vpl.count=2000"});
    options.validation = true;
    options.sync_validation = true;
    auto headless = render::api::Renderer::create(options);
    ASSERT_TRUE(headless.ok()) << headless.error().message;
    EXPECT_NE(&(*headless)->context(), &ctx());
    EXPECT_FALSE((*headless)->device_description().empty());
    auto shared = render::api::Renderer::create(ctx(), options);
    ASSERT_TRUE(shared.ok()) << shared.error().message;
    EXPECT_EQ(&(*shared)->context(), &ctx());

    auto a = render::api::load_scene("cornell");
    auto b = render::api::load_scene("cornell");
    ASSERT_TRUE(a.ok() && b.ok());
    auto fa = api_frames(**headless, *a, 1, {});
    auto fb = api_frames(**shared, *b, 1, {});
    ASSERT_TRUE(fa.ok()) << fa.error().message;
    ASSERT_TRUE(fb.ok()) << fb.error().message;
    expect_same_frames(*fa, *fb);
    EXPECT_EQ((*headless)->validation_messages(), 0);
}

// Switching to another scene object, or reset(), gives exactly a fresh renderer's frames.
TEST_F(Api, SceneSwitchAndResetStartOver) {
    auto fresh = render::api::Renderer::create(ctx());
    auto reused = render::api::Renderer::create(ctx());
    ASSERT_TRUE(fresh.ok() && reused.ok());
    ASSERT_TRUE((*reused)->set("vpl.count", "2000").ok());
    ASSERT_TRUE((*fresh)->set("vpl.count", "2000").ok());

    render::api::Scene arena = render::api::make_arena(render::api::ArenaOptions{});
    ASSERT_TRUE(api_frames(**reused, arena, 2, {}).ok());
    auto cornell = render::api::load_scene("cornell");
    auto cornell_ref = render::api::load_scene("cornell");
    ASSERT_TRUE(cornell.ok() && cornell_ref.ok());
    auto switched = api_frames(**reused, *cornell, 2, {});
    auto ref = api_frames(**fresh, *cornell_ref, 2, {});
    ASSERT_TRUE(switched.ok()) << switched.error().message;
    ASSERT_TRUE(ref.ok()) << ref.error().message;
    expect_same_frames(*switched, *ref);

    // After reset() the same scene object renders its first frame again as a new renderer would.
    ASSERT_TRUE((*reused)->reset().ok());
    auto again = (*reused)->render(*cornell, render::api::FrameInfo{0, 0.0, k_size, k_size});
    ASSERT_TRUE(again.ok()) << again.error().message;
    expect_same_frames(Frames{*again}, Frames{(*ref)[0]});
}

// plan() compiles the frame the renderer would run, and renders nothing.
TEST_F(Api, PlanNamesThePassesRenderRuns) {
    auto renderer = render::api::Renderer::create(ctx());
    ASSERT_TRUE(renderer.ok());
    ASSERT_TRUE((*renderer)->set("gi", "direct").ok());
    auto scene = render::api::load_scene("sphere-on-plane");
    ASSERT_TRUE(scene.ok()) << scene.error().message;
    auto plan = (*renderer)->plan(*scene, render::api::FrameInfo{0, 0.0, k_size, k_size});
    ASSERT_TRUE(plan.ok()) << plan.error().message;
    ASSERT_TRUE((*renderer)->reset().ok());
    auto frame = (*renderer)->render(*scene, render::api::FrameInfo{0, 0.0, k_size, k_size});
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    ASSERT_FALSE(frame->passes.empty());
    for (const auto& p : frame->passes) EXPECT_NE(plan->find(p.name), std::string::npos) << p.name << " in\n" << *plan;
}

}  // namespace
