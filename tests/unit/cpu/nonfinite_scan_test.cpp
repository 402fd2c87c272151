// The NaN/Inf policy's debug check (render/nonfinite_scan.h): the first stage holding a non-finite value is named.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "render/cpu/cpu_renderer.h"
#include "render/nonfinite_scan.h"
#include "runtime/scene/builtin_scenes.h"
#include "tests/support/render_test.h"

namespace {

TEST(NonFiniteScan, NamesTheFirstStageInOrderAndThePixel) {
    rt::Image a(4, 3), b(4, 3), c(4, 3);
    b.pixel(2, 1)[1] = std::numeric_limits<float>::quiet_NaN();
    c.pixel(0, 0)[0] = std::numeric_limits<float>::infinity();
    EXPECT_TRUE(render::first_non_finite({{"gbuffer.normal", "pass 'gbuffer'", &a}}).ok());
    auto st = render::first_non_finite({{"gbuffer.normal", "pass 'gbuffer'", &a},
                                        {"indirect", "pass 'lgh-splat'", &b},
                                        {"final", "pass 'compose'", &c}});
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error().message.find("'indirect'"), std::string::npos) << st.error().message;
    EXPECT_NE(st.error().message.find("lgh-splat"), std::string::npos);
    EXPECT_NE(st.error().message.find("(2, 1)"), std::string::npos);
    EXPECT_EQ(st.error().message.find("'final'"), std::string::npos) << "only the first stage is named";
}

// A well-behaved frame of the mirror passes the check with every stage scanned.
TEST(NonFiniteScan, CornellFrameOfTheMirrorIsFinite) {
    auto scene = rt::make_builtin_scene("cornell");
    ASSERT_TRUE(scene.ok());
    test::RenderSetup setup;
    setup.width = setup.height = 24;
    ASSERT_TRUE(setup.settings.set("gi", "lgh").ok());
    ASSERT_TRUE(setup.settings.set("vpl.count", "3000").ok());
    ASSERT_TRUE(setup.settings.set("debug.nonfinite", "on").ok());
    auto snap = test::snapshot_of(*scene, setup);
    ASSERT_TRUE(snap.ok());
    render::cpu::CpuRenderer cpu;
    auto out = cpu.render(*snap, {}, {});
    EXPECT_TRUE(out.ok()) << out.error().message;
}

}  // namespace
