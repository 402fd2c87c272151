// The GPU memory budget (issue R1, render/memory_budget.h): the storage a frame's settings need is estimated
// from the driver's memory requirements before it is allocated and matches what the frame then reserves; the
// frame's estimate including its transients matches what the allocator holds after it; over the budget the
// frame is refused before it allocates anything (storage) or before its graph allocates and runs (transients),
// with an error that names the budget and the largest resources, and the renderer stays usable.
#include <gtest/gtest.h>

#include "render/gpu_renderer.h"
#include "render/vk/memory.h"
#include "runtime/scene/builtin_arena.h"
#include "runtime/scene/builtin_scenes.h"
#include "tests/support/gpu_test.h"
#include "tests/support/render_test.h"

namespace {

using test::GpuTest;

constexpr double k_mib = 1024.0 * 1024.0;
const char* const k_storages[] = {"vpls", "lgh", "many_lights", "temporal_history"};

rt::Scene cornell() {
    auto s = rt::make_builtin_scene("cornell");
    EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message);
    return s.ok() ? std::move(*s) : rt::Scene{};
}

rt::Settings settings_of(std::initializer_list<std::pair<const char*, const char*>> kv) {
    rt::Settings s;
    for (const auto& [k, v] : kv) EXPECT_TRUE(s.set(k, v).ok()) << k;
    return s;
}

struct Attempt {
    rt::Result<render::FrameOutputs> out;
    render::vk::MemoryStats before, after;
};

// One frame on `gpu`, with the allocator's figures around it.
Attempt render_on(render::vk::Context& ctx, render::GpuRenderer& gpu, const rt::Scene& scene, int size,
                  const rt::Settings& settings) {
    test::RenderSetup setup;
    setup.width = setup.height = size;
    setup.settings = settings;
    auto snap = test::snapshot_of(scene, setup);
    EXPECT_TRUE(snap.ok()) << (snap.ok() ? "" : snap.error().message);
    Attempt a{rt::Error{"no snapshot"}, ctx.allocator().stats(), {}};
    if (snap.ok()) a.out = gpu.render(*snap, {});
    a.after = ctx.allocator().stats();
    return a;
}

std::unique_ptr<render::GpuRenderer> renderer(render::vk::Context& ctx) {
    auto r = render::GpuRenderer::create(ctx);
    EXPECT_TRUE(r.ok());
    return r.ok() ? std::move(*r) : nullptr;
}

class MemoryBudgetTest : public GpuTest {};

// The planned size of every storage (before the frame allocated anything) equals what the frame then held
// when its graph was compiled; the storages the frame uses are not empty. Cornell with the LGH, temporal
// filtering and the final indirect's history; the arena with many-light members.
TEST_F(MemoryBudgetTest, PlannedStorageEqualsWhatTheFrameReserves) {
    struct Case {
        const char* name;
        rt::Scene scene;
        rt::Settings settings;
        std::vector<std::string> used;
    };
    rt::ArenaOptions ao;
    ao.point_lights = 200;
    ao.light_range = 0.0f;
    Case cases[] = {
        {"cornell lgh + temporal", cornell(),
         settings_of({{"gi", "lgh"}, {"temporal", "on"}, {"temporal.indirect", "on"}, {"vpl.count", "20000"}}),
         {"vpls", "lgh", "temporal_history"}},
        {"arena many lights", rt::make_arena(ao), settings_of({{"gi", "direct"}, {"direct.many_lights", "on"}}),
         {"many_lights"}},
    };
    for (Case& c : cases) {
        SCOPED_TRACE(c.name);
        auto gpu = renderer(ctx());
        ASSERT_TRUE(gpu);
        const Attempt a = render_on(ctx(), *gpu, c.scene, 48, c.settings);
        ASSERT_TRUE(a.out.ok()) << a.out.error().message;
        const auto& counters = a.out->counters;
        for (const char* s : k_storages) {
            const double planned = counters.at(std::string("memory.planned.") + s);
            const double held = counters.at(std::string("memory.frame.") + s);
            EXPECT_EQ(planned, held) << s;
            const bool used = std::find(c.used.begin(), c.used.end(), s) != c.used.end();
            if (used) EXPECT_GT(held, 0.0) << s;
            else EXPECT_EQ(held, 0.0) << s;
        }
    }
}

// On a fresh renderer (empty transient pool) the frame's estimate, taken before the graph allocated its
// transients, equals everything the allocator holds after the frame: each transient slot's size from the
// driver's requirements is what the pool then created. Brute-force IR (no LGH refit after the frame) and
// direct light only, two sizes.
TEST_F(MemoryBudgetTest, FrameEstimateEqualsTheAllocatorAfterTheFrame) {
    const rt::Scene scene = cornell();
    for (const char* gi : {"ir", "direct"})
        for (int size : {32, 96}) {
            SCOPED_TRACE(std::string(gi) + " " + std::to_string(size));
            auto gpu = renderer(ctx());
            ASSERT_TRUE(gpu);
            const Attempt a = render_on(ctx(), *gpu, scene, size, settings_of({{"gi", gi}, {"vpl.count", "3000"}}));
            ASSERT_TRUE(a.out.ok()) << a.out.error().message;
            const double frame_bytes = a.out->counters.at("memory.frame_mib") * k_mib;   // exact: bytes / 2^20
            EXPECT_EQ(frame_bytes, double(a.after.used_bytes));
            EXPECT_GT(a.out->counters.at("memory.frame.transients"), double(size * size * 16));
        }
}

// Storage over the budget: refused before anything is allocated (the allocator's figures are unchanged), the
// error names the budget and the two largest storages; the same renderer renders once the budget allows it.
TEST_F(MemoryBudgetTest, StorageOverTheBudgetIsRefusedBeforeAllocation) {
    const rt::Scene scene = cornell();
    auto gpu = renderer(ctx());
    ASSERT_TRUE(gpu);
    rt::Settings s = settings_of({{"gi", "lgh"}, {"vpl.count", "600000"}, {"gpu.memory_budget", "16"}});
    const Attempt refused = render_on(ctx(), *gpu, scene, 32, s);
    ASSERT_FALSE(refused.out.ok());
    const std::string& msg = refused.out.error().message;
    for (const char* part : {"gpu.memory_budget", "the frame's storage", "budget of 16.0 MiB", "lgh ", "vpls ",
                             "not started"})
        EXPECT_NE(msg.find(part), std::string::npos) << part << " in: " << msg;
    EXPECT_EQ(refused.after.used_bytes, refused.before.used_bytes);
    EXPECT_EQ(refused.after.device_bytes, refused.before.device_bytes);

    ASSERT_TRUE(s.set("gpu.memory_budget", "0").ok());   // 0: the device's heap
    const Attempt ok = render_on(ctx(), *gpu, scene, 32, s);
    ASSERT_TRUE(ok.out.ok()) << ok.out.error().message;
    EXPECT_EQ(ok.out->counters.at("memory.budget_mib") * k_mib, double(ctx().info().heap_size));
    EXPECT_GT(ok.out->counters.at("memory.frame.vpls"), 600000.0 * 0.5 * 48.0);
}

// Transients over the budget: the storage check passes (direct light needs none), the frame's check refuses it
// after compiling and before the graph allocates its transients: the allocator grew only by the scene's upload,
// far less than the transients the message names, led by the G-buffer's images.
TEST_F(MemoryBudgetTest, TransientsOverTheBudgetAreRefusedBeforeTheFrameRuns) {
    const rt::Scene scene = cornell();
    auto gpu = renderer(ctx());
    ASSERT_TRUE(gpu);
    const rt::Settings s = settings_of({{"gi", "direct"}, {"gpu.memory_budget", "4"}});
    const Attempt refused = render_on(ctx(), *gpu, scene, 512, s);
    ASSERT_FALSE(refused.out.ok());
    const std::string& msg = refused.out.error().message;
    for (const char* part : {"gpu.memory_budget: the frame needs", "budget of 4.0 MiB", "gbuffer.", "(transient) 4.0 MiB",
                             "not started"})
        EXPECT_NE(msg.find(part), std::string::npos) << part << " in: " << msg;
    EXPECT_LT(refused.after.used_bytes - refused.before.used_bytes, uint64_t(1) << 20);

    const Attempt ok = render_on(ctx(), *gpu, scene, 64, s);   // 64^2 fits in 4 MiB
    ASSERT_TRUE(ok.out.ok()) << ok.out.error().message;
    EXPECT_LE(ok.out->counters.at("memory.frame_mib"), 4.0);
}

}  // namespace
