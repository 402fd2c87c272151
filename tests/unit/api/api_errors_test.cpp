// Bad input through the public API comes back as an rt::Error whose message names what was wrong, renders
// nothing half-way, and leaves the renderer usable.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "render/api/gridlight.h"
#include "render/vk/context.h"
#include "tests/support/gpu_test.h"

namespace {

constexpr int k_size = 16;

class ApiErrors : public test::GpuTest {
protected:
    void SetUp() override {
        test::GpuTest::SetUp();
        auto r = render::api::Renderer::create(ctx());
        ASSERT_TRUE(r.ok()) << r.error().message;
        renderer_ = std::move(*r);
        ASSERT_TRUE(renderer_->set("gi", "direct").ok());
        auto s = render::api::load_scene("sphere-on-plane");
        ASSERT_TRUE(s.ok()) << s.error().message;
        scene_ = std::move(*s);
    }
    void TearDown() override {
        renderer_.reset();
        test::GpuTest::TearDown();
    }

    // The error of rendering `frame`, or "" when it rendered.
    std::string render_error(const render::api::Scene& scene, render::api::FrameInfo frame,
                             const render::api::FrameRequest& request = {}) {
        auto out = renderer_->render(scene, frame, request);
        return out.ok() ? std::string() : out.error().message;
    }
    // After an error the renderer still renders a good frame.
    void expect_still_renders() {
        auto out = renderer_->render(scene_, render::api::FrameInfo{0, 0.0, k_size, k_size});
        ASSERT_TRUE(out.ok()) << out.error().message;
        EXPECT_EQ(out->final.width, k_size);
        EXPECT_EQ(out->final.height, k_size);
    }

    std::unique_ptr<render::api::Renderer> renderer_;
    render::api::Scene scene_;
};

TEST_F(ApiErrors, EmptySize) {
    for (auto [w, h] : {std::pair{0, 16}, std::pair{16, 0}, std::pair{-3, 16}}) {
        const std::string e = render_error(scene_, render::api::FrameInfo{0, 0.0, w, h});
        EXPECT_NE(e.find(rt::str("output size ", w, "x", h, " is empty")), std::string::npos) << e;
        EXPECT_NE(e.find("sphere-on-plane"), std::string::npos) << e;
    }
    expect_still_renders();
}

TEST_F(ApiErrors, SizeBeyondTheDevice) {
    const uint32_t max_dim = ctx().info().limits.maxImageDimension2D;
    const int w = int(max_dim) + 1;
    const std::string e = render_error(scene_, render::api::FrameInfo{0, 0.0, w, 8});
    EXPECT_NE(e.find("maxImageDimension2D"), std::string::npos) << e;
    EXPECT_NE(e.find(std::to_string(w)), std::string::npos) << e;
    expect_still_renders();
}

TEST_F(ApiErrors, NonFiniteTime) {
    for (double t : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
        const std::string e = render_error(scene_, render::api::FrameInfo{3, t, k_size, k_size});
        EXPECT_NE(e.find("frame 3: time"), std::string::npos) << e;
        EXPECT_NE(e.find("not finite"), std::string::npos) << e;
    }
    expect_still_renders();
}

TEST_F(ApiErrors, SceneWithoutCamera) {
    render::api::Scene empty;
    empty.name = "my-level";
    const std::string e = render_error(empty, render::api::FrameInfo{0, 0.0, k_size, k_size});
    EXPECT_NE(e.find("my-level"), std::string::npos) << e;
    EXPECT_NE(e.find("no camera"), std::string::npos) << e;
    expect_still_renders();
}

TEST_F(ApiErrors, UnknownStageOutput) {
    render::api::FrameRequest request;
    request.exports = {"no-such-stage"};
    const std::string e = render_error(scene_, render::api::FrameInfo{0, 0.0, k_size, k_size}, request);
    EXPECT_NE(e.find("'no-such-stage'"), std::string::npos) << e;
    expect_still_renders();
}

TEST_F(ApiErrors, SettingsAreChecked) {
    rt::Status unknown = renderer_->set("no.such.key", "1");
    ASSERT_FALSE(unknown.ok());
    EXPECT_NE(unknown.error().message.find("no.such.key"), std::string::npos) << unknown.error().message;
    rt::Status range = renderer_->set("shadow.samples", "99");
    ASSERT_FALSE(range.ok());
    EXPECT_NE(range.error().message.find("shadow.samples"), std::string::npos) << range.error().message;
    EXPECT_NE(range.error().message.find("99"), std::string::npos) << range.error().message;
    // Rejected values are not applied.
    EXPECT_FALSE(renderer_->settings().is_set("no.such.key"));
    EXPECT_FALSE(renderer_->settings().is_set("shadow.samples"));
    EXPECT_EQ(renderer_->settings().choice("gi"), "direct");
    expect_still_renders();
}

TEST_F(ApiErrors, CpuOnlySettingOnTheGpu) {
    ASSERT_TRUE(renderer_->set("gi", "pathtrace").ok());
    const std::string e = render_error(scene_, render::api::FrameInfo{0, 0.0, k_size, k_size});
    EXPECT_NE(e.find("pathtrace"), std::string::npos) << e;
    ASSERT_TRUE(renderer_->set("gi", "direct").ok());
    expect_still_renders();
}

TEST_F(ApiErrors, BadSceneName) {
    auto s = render::api::load_scene("no-such-scene");
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("no-such-scene"), std::string::npos) << s.error().message;
}

}  // namespace
