// The public headers compile on their own (this file includes nothing before them) and bring in none of the
// heavy third-party headers: an embedding engine's translation units stay light.
#include "render/api/gridlight.h"

#if defined(VULKAN_CORE_H_) || defined(VK_VERSION_1_0)
#error "render/api/gridlight.h includes the Vulkan headers"
#endif
#if defined(RTC_VERSION_MAJOR) || defined(RTC_VERSION)
#error "render/api/gridlight.h includes the Embree headers"
#endif
#if defined(OIIO_VERSION) || defined(OPENIMAGEIO_VERSION_H)
#error "render/api/gridlight.h includes the OpenImageIO headers"
#endif
#if defined(NLOHMANN_JSON_VERSION_MAJOR) || defined(INCLUDE_NLOHMANN_JSON_HPP_)
#error "render/api/gridlight.h includes nlohmann/json"
#endif
#if defined(TINY_GLTF_H_)
#error "render/api/gridlight.h includes tinygltf"
#endif

#include <gtest/gtest.h>

namespace {

TEST(ApiHeaders, FrameInfoFollowsTheScheduleContext) {
    const ecs::FrameContext ctx = ecs::FrameContext{}.next(0.25).next(0.25);
    const render::api::FrameInfo f = render::api::FrameInfo::from(ctx, 64, 32);
    EXPECT_EQ(f.index, 2u);
    EXPECT_EQ(f.time, 0.5);
    EXPECT_EQ(f.width, 64);
    EXPECT_EQ(f.height, 32);
}

TEST(ApiHeaders, TotalGpuTimeIsTheSumOfThePasses) {
    render::api::FrameOutputs out;
    out.passes = {{"a", 1.5}, {"b", 0.25}, {"c", 0.0}};
    EXPECT_EQ(render::api::total_gpu_ms(out), 1.75);
    EXPECT_EQ(render::api::total_gpu_ms(render::api::FrameOutputs{}), 0.0);
}

TEST(ApiHeaders, SceneSystemsAreTheUpdatePhaseAnimation) {
    render::api::Scene scene = render::api::make_arena(render::api::ArenaOptions{4, 1});
    ecs::Schedule schedule;
    render::api::add_scene_systems(schedule, scene);
    const auto names = schedule.names(ecs::Phase::update);
    ASSERT_EQ(names.size(), 2u);
    EXPECT_EQ(names[0], "animate");
    EXPECT_EQ(names[1], "animate-terrain");
    EXPECT_EQ(schedule.size(ecs::Phase::extract) + schedule.size(ecs::Phase::render), 0u);
}

}  // namespace
