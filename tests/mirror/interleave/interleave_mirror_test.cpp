// Interleaved sampling (issue L5): the layout (odd sizes, no pixel dropped or duplicated), every GPU stage against
// the CPU mirror fed the GPU's input of that stage (de-interleaved G-buffer, partitioned splat, shadow winners,
// re-interleave, geometry-aware filter, ratio), energy of the re-interleaved splat over a flat wall, and the
// whole frame of the GPU against the CPU renderer.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>

#include "render/cpu/cpu_interleave.h"
#include "render/cpu/cpu_lgh_shadow.h"
#include "render/cpu/cpu_lgh_splat.h"
#include "render/cpu/ray_scene.h"
#include "render/passes/interleave.h"
#include "render/passes/lgh_shadow.h"
#include "render/scene_geometry.h"
#include "runtime/scene/builtin_scenes.h"
#include "tests/support/gpu_test.h"
#include "tests/support/render_test.h"

namespace {

using test::GpuTest;

using test::buffer_of;

rt::Settings settings(const std::string& n, bool shadows, const std::string& vpls = "16130") {
    rt::Settings s;
    EXPECT_TRUE(s.set("gi", "lgh").ok());
    EXPECT_TRUE(s.set("vpl.count", vpls).ok());
    EXPECT_TRUE(s.set("lgh.alpha", "2").ok());
    EXPECT_TRUE(s.set("lgh.shadows", shadows ? "on" : "off").ok());
    EXPECT_TRUE(s.set("shadow.samples", "4").ok());
    EXPECT_TRUE(s.set("interleave", n).ok());
    return s;
}

using Frame = test::GpuFrame;

Frame render_gpu(render::vk::Context& ctx, int w, int h, const rt::Settings& s, std::vector<std::string> exports) {
    auto scene = rt::make_builtin_scene("cornell");
    EXPECT_TRUE(scene.ok());
    return test::render_gpu_frame(ctx, *scene, w, h, s, std::move(exports));
}

using test::gbuffer_of;

double max_abs_diff(const rt::Image& a, const rt::Image& b) {
    EXPECT_EQ(a.width, b.width);
    EXPECT_EQ(a.height, b.height);
    double m = 0;
    for (size_t i = 0; i < std::min(a.rgba.size(), b.rgba.size()); ++i)
        if (i % 4 != 3) m = std::max(m, double(std::abs(a.rgba[i] - b.rgba[i])));
    return m;
}

double relmse_geometry(const rt::Image& a, const rt::Image& b, const rt::Image& position) {
    std::vector<uint8_t> mask(size_t(position.width) * position.height);
    for (size_t p = 0; p < mask.size(); ++p) mask[p] = position.rgba[p * 4 + 3] > 0.0f;
    return test::masked_relmse(a, b, mask);
}

// Every screen pixel has exactly one de-interleaved pixel and back; the padding maps beyond the screen.
TEST(InterleaveLayout, IsABijectionWithPaddingForOddSizes) {
    for (uint32_t n : {1u, 2u, 3u, 4u, 8u})
        for (auto [w, h] : {std::pair{257u, 131u}, std::pair{64u, 64u}, std::pair{5u, 3u}}) {
            const shared::InterleaveLayout l = shared::interleave_layout(n, w, h);
            const uint32_t tw = shared::interleave_image_width(l), th = shared::interleave_image_height(l);
            ASSERT_GE(tw, w);
            ASSERT_GE(th, h);
            ASSERT_LT(tw - w, n);
            std::set<uint64_t> seen;
            for (uint32_t y = 0; y < h; ++y)
                for (uint32_t x = 0; x < w; ++x) {
                    const glm::uvec2 d = shared::interleave_tile_pixel(l, {x, y});
                    ASSERT_LT(d.x, tw);
                    ASSERT_LT(d.y, th);
                    ASSERT_TRUE(seen.insert(uint64_t(d.y) * tw + d.x).second) << "pixel duplicated";
                    ASSERT_EQ(shared::interleave_screen_pixel(l, d), glm::uvec2(x, y));
                    ASSERT_EQ(shared::interleave_hash_pixel(l, d), y * w + x);
                    ASSERT_EQ(shared::interleave_pixel_tile(l, d), (y % n) * n + x % n);
                }
            size_t padding = 0;
            for (uint32_t y = 0; y < th; ++y)
                for (uint32_t x = 0; x < tw; ++x) {
                    const glm::uvec2 s = shared::interleave_screen_pixel(l, {x, y});
                    padding += s.x >= w || s.y >= h;
                }
            EXPECT_EQ(padding + seen.size(), size_t(tw) * th);
            // The mirror's de-interleave and re-interleave: the identity on the screen.
            rt::Image im(static_cast<int>(w), static_cast<int>(h));
            for (size_t i = 0; i < im.rgba.size(); ++i) im.rgba[i] = float(i);
            EXPECT_EQ(render::cpu::cpu_reinterleave(render::cpu::cpu_deinterleave(im, l), l).rgba, im.rgba);
        }
    EXPECT_EQ(shared::interleave_scale(1), 1.0f);
    EXPECT_EQ(shared::interleave_scale(4), 16.0f);
}

const std::vector<std::string> k_exports = {
    "lgh", "gbuffer.ids", "gbuffer.position", "gbuffer.normal", "gbuffer.albedo", "gbuffer.motion",
    "interleave.gbuffer.position", "interleave.gbuffer.normal", "interleave.gbuffer.albedo",
    "interleave.gbuffer.motion", "interleave.tiles.splat", "interleave.tiles.s", "interleave.tiles.u",
    "interleave.splat", "interleave.s", "interleave.u", "shadow.slots", "shadow.sums.0", "shadow.s", "shadow.u",
    "indirect.unshadowed", "indirect"};

class InterleaveStages : public GpuTest, public ::testing::WithParamInterface<int> {};

// Each GPU stage against the mirror fed the GPU's input of that stage, at an odd size (257 x 131 at n = 4 would
// also do; 97 x 61 keeps the test short and is odd in both axes and for every n).
TEST_P(InterleaveStages, MatchTheMirrorStageByStage) {
    const int n = GetParam(), w = 97, h = 61;
    Frame f = render_gpu(ctx(), w, h, settings(std::to_string(n), true), k_exports);
    const render::FrameOutputs& o = f.out;
    const shared::InterleaveLayout il = shared::interleave_layout(uint32_t(n), uint32_t(w), uint32_t(h));
    const render::cpu::GBufferImages sg = gbuffer_of(o, "gbuffer.");
    const render::cpu::GBufferImages tg = gbuffer_of(o, "interleave.gbuffer.");

    // De-interleave: exact copies, the padding without geometry.
    const render::cpu::GBufferImages cg = render::cpu::cpu_deinterleave(sg, il);
    EXPECT_EQ(max_abs_diff(tg.position, cg.position), 0.0);
    EXPECT_EQ(max_abs_diff(tg.normal, cg.normal), 0.0);
    EXPECT_EQ(max_abs_diff(tg.albedo, cg.albedo), 0.0);
    EXPECT_EQ(max_abs_diff(tg.motion, cg.motion), 0.0);
    size_t geo_screen = 0, geo_tiles = 0;
    for (size_t i = 3; i < sg.position.rgba.size(); i += 4) geo_screen += sg.position.rgba[i] > 0.0f;
    for (size_t i = 3; i < tg.position.rgba.size(); i += 4) geo_tiles += tg.position.rgba[i] > 0.0f;
    EXPECT_EQ(geo_screen, geo_tiles);
    EXPECT_GT(geo_screen, size_t(w * h / 2));

    // The partitioned splat on the GPU's de-interleaved G-buffer and lights.
    const auto header = buffer_of<shared::LghHeader>(o, "lgh.header").at(0);
    const auto lights = buffer_of<shared::GridLight>(o, "lgh.lights");
    const render::passes::SplatOptions so = render::passes::splat_options(f.snap);
    ASSERT_EQ(so.interleave, uint32_t(n));
    const shared::SplatParams sp = render::cpu::splat_params(header, so.alpha, so.min_level, so.eps);
    const rt::Image splat = render::cpu::cpu_lgh_splat(tg, lights, {}, sp, nullptr, &il);
    const double e_splat = relmse_geometry(o.images.at("interleave.tiles.splat"), splat, tg.position);
    std::printf("n = %d: de-interleaved splat GPU vs CPU relmse %.3g\n", n, e_splat);
    EXPECT_LE(e_splat, 1e-6);

    // Selection: the same winners per de-interleaved pixel and sub-sample.
    const shared::ShadowParams shp = render::passes::shadow_params(so);
    const render::cpu::ShadowSelection sel = render::cpu::cpu_shadow_select(tg, lights, sp, shp, &il);
    const auto slots = buffer_of<uint64_t>(o, "shadow.slots");
    ASSERT_EQ(slots.size(), sel.slots.size());
    size_t same = 0, winners = 0;
    for (size_t i = 0; i < slots.size(); ++i) {
        same += (slots[i] & 0xffffffffu) == (sel.slots[i] & 0xffffffffu);
        winners += sel.slots[i] != ~uint64_t(0);
    }
    std::printf("n = %d: %zu of %zu sub-samples with the same winner (%zu with a candidate)\n", n, same,
                slots.size(), winners);
    EXPECT_GT(winners, slots.size() / 3);
    EXPECT_GE(double(same), 0.9999 * double(slots.size()));

    // Shadow rays from the GPU's winners and sums (in de-interleaved space).
    render::cpu::ShadowSelection gsel;
    gsel.samples = 4;
    gsel.slots = slots;
    const rt::Image& sums0 = o.images.at("shadow.sums.0");
    for (size_t p = 0; p < slots.size() / 4; ++p)
        for (size_t m = 0; m < 4; ++m) gsel.sums.push_back(sums0.rgba[p * 4 + m]);
    render::SceneGeometry geometry;
    ASSERT_TRUE(geometry.update(f.snap).ok());
    auto rays = render::cpu::RayScene::create(geometry.scene());
    ASSERT_TRUE(rays.ok());
    const render::cpu::ShadowTrace tr =
        render::cpu::cpu_shadow_trace(tg, lights, gsel, sp, shp, **rays, f.snap.ray_epsilon, &il);
    EXPECT_LE(relmse_geometry(o.images.at("interleave.tiles.u"), tr.u, tg.position), 1e-8);
    const double e_s = relmse_geometry(o.images.at("interleave.tiles.s"), tr.s, tg.position);
    std::printf("n = %d: S GPU vs CPU relmse %.3g\n", n, e_s);
    EXPECT_LE(e_s, 1e-3);   // a grazing ray may differ between the GPU's BVH and Embree

    // Re-interleave: exact.
    EXPECT_EQ(max_abs_diff(o.images.at("interleave.splat"),
                           render::cpu::cpu_reinterleave(o.images.at("interleave.tiles.splat"), il)), 0.0);
    EXPECT_EQ(max_abs_diff(o.images.at("interleave.s"), render::cpu::cpu_reinterleave(o.images.at("interleave.tiles.s"), il)), 0.0);
    EXPECT_EQ(max_abs_diff(o.images.at("interleave.u"), render::cpu::cpu_reinterleave(o.images.at("interleave.tiles.u"), il)), 0.0);

    // The geometry-aware filter on the GPU's merged images.
    const render::passes::InterleaveFilterOptions fo = render::passes::interleave_filter_options(f.snap);
    const std::vector<rt::Image> filt = render::cpu::cpu_interleave_filter(
        sg, {&o.images.at("interleave.splat"), &o.images.at("interleave.s"), &o.images.at("interleave.u")},
        fo.depth_threshold, fo.normal_threshold);
    const double e_f = relmse_geometry(o.images.at("indirect.unshadowed"), filt[0], sg.position);
    std::printf("n = %d: filtered splat GPU vs CPU relmse %.3g\n", n, e_f);
    EXPECT_LE(e_f, 1e-8);
    EXPECT_LE(relmse_geometry(o.images.at("shadow.s"), filt[1], sg.position), 1e-8);
    EXPECT_LE(relmse_geometry(o.images.at("shadow.u"), filt[2], sg.position), 1e-8);

    // The ratio denoise on the GPU's filtered images.
    const render::cpu::ShadowTrace fsu{o.images.at("shadow.s"), o.images.at("shadow.u")};
    const rt::Image ind = render::cpu::cpu_shadow_denoise(sg, o.images.at("indirect.unshadowed"), fsu,
                                                          render::passes::k_shadow_denoise_steps);
    const double e = relmse_geometry(o.images.at("indirect"), ind, sg.position);
    std::printf("n = %d: indirect GPU vs CPU relmse %.3g\n", n, e);
    EXPECT_LE(e, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(N, InterleaveStages, ::testing::Values(2, 3, 4));

// The whole frame at 257 x 131: the GPU renderer against the CPU renderer from the same snapshot, fed the GPU's
// G-buffer, VPLs and LGH (so only the interleave stages and the shadow rays differ).
TEST_F(GpuTest, OddSizedFramesMatchTheCpuRenderer) {
    for (int n : {2, 4}) {
        Frame f = render_gpu(ctx(), 257, 131, settings(std::to_string(n), true, "10000"),
                             {"vpls", "lgh", "gbuffer.ids", "gbuffer.position", "gbuffer.normal", "gbuffer.albedo",
                              "gbuffer.emission", "gbuffer.motion", "indirect", "interleave.splat"});
        const render::FrameOutputs& o = f.out;
        auto c = test::cpu_render_from_gpu(f.snap, o, {"indirect", "interleave.splat"});
        ASSERT_TRUE(c.ok()) << c.error().message;
        const rt::Image& position = o.images.at("gbuffer.position");
        const double es = relmse_geometry(o.images.at("interleave.splat"), c->images.at("interleave.splat"), position);
        const double e = relmse_geometry(o.images.at("indirect"), c->images.at("indirect"), position);
        std::printf("257x131, n = %d: re-interleaved splat relmse %.3g, indirect relmse %.3g\n", n, es, e);
        EXPECT_LE(es, 1e-6);
        EXPECT_LE(e, 1e-3);
    }
}

// Energy: over a flat wall (cornell's back wall), the mean of the re-interleaved unfiltered splat equals the
// non-interleaved splat's mean within the statistical tolerance of the n x n blocks' differences.
TEST_F(GpuTest, ReinterleavedSplatKeepsTheMeanOverAFlatWall) {
    const int size = 128;
    Frame ref = render_gpu(ctx(), size, size, settings("1", false), {"indirect.unshadowed", "gbuffer.position", "gbuffer.normal"});
    const rt::Image& full = ref.out.images.at("indirect.unshadowed");
    const rt::Image& pos = ref.out.images.at("gbuffer.position");
    const rt::Image& nrm = ref.out.images.at("gbuffer.normal");
    auto on_wall = [&](int x, int y) {
        const size_t i = (size_t(y) * size + x) * 4;
        return pos.rgba[i + 3] > 0.0f && std::abs(nrm.rgba[i + 2]) > 0.999f && pos.rgba[i + 2] > 0.55f;
    };
    for (int n : {2, 4}) {
        Frame f = render_gpu(ctx(), size, size, settings(std::to_string(n), false), {"interleave.splat"});
        const rt::Image& il = f.out.images.at("interleave.splat");
        // Per n x n block entirely on the wall: the block's mean difference (interleaved - full), luminance-like
        // green channel.
        std::vector<double> diffs;
        double full_sum = 0, il_sum = 0;
        size_t pixels = 0;
        for (int by = 0; by + n <= size; by += n)
            for (int bx = 0; bx + n <= size; bx += n) {
                bool all = true;
                for (int y = by; y < by + n && all; ++y)
                    for (int x = bx; x < bx + n && all; ++x) all = on_wall(x, y);
                if (!all) continue;
                double d = 0;
                for (int y = by; y < by + n; ++y)
                    for (int x = bx; x < bx + n; ++x) {
                        const size_t i = (size_t(y) * size + x) * 4 + 1;
                        d += il.rgba[i] - full.rgba[i];
                        full_sum += full.rgba[i];
                        il_sum += il.rgba[i];
                        ++pixels;
                    }
                diffs.push_back(d / (n * n));
            }
        ASSERT_GT(diffs.size(), 100u);
        double mean = 0, var = 0;
        for (double d : diffs) mean += d;
        mean /= double(diffs.size());
        for (double d : diffs) var += (d - mean) * (d - mean);
        var /= double(diffs.size() - 1);
        const double se = std::sqrt(var / double(diffs.size()));
        const double full_mean = full_sum / double(pixels);
        std::printf("n = %d: wall (%zu pixels) mean full %.5g, interleaved %.5g, difference %.3g (%.2f %%), 4 se %.3g\n",
                    n, pixels, full_mean, il_sum / double(pixels), mean, 100.0 * mean / full_mean, 4 * se);
        EXPECT_LE(std::abs(mean), 4.0 * se + 1e-3 * full_mean);
        EXPECT_LE(std::abs(mean), 0.05 * full_mean);
    }
}

}  // namespace
