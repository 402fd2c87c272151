// The editor end to end: a script drives the UI through injected input (select the ceiling light, type a new
// position, switch gi to lgh, type a new alpha, save, screenshot) in a real window under xvfb-run with the
// validation layer and synchronization validation on (any message fails). It starts in gi=direct so that the
// click on gi=lgh is a change. Checked afterwards:
//   - the saved scene reloads to the same ECS state as the editor's (every component field of every entity,
//     the settings), and has the moved light and the new alpha;
//   - the frame log shows the LGH imported while nothing changed, rebuilt after the light moved, and not rebuilt
//     after an alpha change (alpha only changes the splat);
//   - the golden: the viewport region of the screenshot after N progressive frames (and the editor's linear frame)
//     match the offline `gridlight render` of the saved scene at the same size and frame count, by the golden
//     comparison (runtime/golden/compare.h) with the tolerances below.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "ecs/components/transform.h"
#include "runtime/golden/compare.h"
#include "runtime/golden/frame_images.h"
#include "runtime/image.h"
#include "runtime/scene/scene_file.h"
#include "tests/editor/editor_test_util.h"
#include "tests/support/test_paths.h"

namespace {

using namespace edtest;

// Progressive frames the golden compares after the last edit (frames 0..7 of the sequence: the temporal filter
// runs from the second on), = `gridlight render --frames 8`.
constexpr int k_golden_frames = 8;

// Tolerances of the viewport-vs-render golden (tests/editor/README.md, "The viewport golden and its
// calibration"): the floors
// (rt::golden::tolerance_floors()). The editor restarts its frame sequence at an edit, so the viewport after N
// refinement frames is the same computation as the offline render of the saved scene: measured bit-exact
// (editor vs offline in 3 runs, offline vs offline), so 3 x the largest difference is 0 and the floors apply, as
// for the deterministic golden cases. The seed spread (LDR-FLIP mean 0.042, HDR-FLIP mean 0.10: what a wrong
// frame sequence looks like) is far above them and is deliberately not tolerated.
rt::golden::Tolerances golden_tolerances() { return rt::golden::tolerance_floors(); }

// Crops the w x h rectangle at (x, y) of `im`.
rt::Image crop(const rt::Image& im, int x, int y, int w, int h) {
    rt::Image out(w, h);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i)
            for (int k = 0; k < 4; ++k) out.rgba[(size_t(j) * w + i) * 4 + k] = im.pixel(x + i, y + j)[k];
    return out;
}

TEST(EditorScript, MoveLightChangeAlphaSaveReloadAndGolden) {
    const std::string dir = test::temp_dir();
    const std::string saved = dir + "/saved.json", shot = dir + "/shot.png", log = dir + "/frames.jsonl";
    const std::string state = dir + "/state.json", frame = dir + "/editor-frame";
    // Line numbers matter: the frame log names the script line each frame was rendered under.
    const std::string script =
        "wait_idle\n"                                   // 1
        "click settings.gi.lgh\n"                       // 2
        "wait_idle\n"                                   // 3
        "select ceiling-light\n"                        // 4
        "set transform.position.x 0.25\n"               // 5
        "wait_idle\n"                                   // 6
        "set editor.progressive " + std::to_string(k_golden_frames - 1) + "\n"   // 7: more refinement from now on
        "set settings.lgh.alpha 0.5\n"                  // 8
        "click stage.markers\n"                         // 9: the viewport shows only the frame
        "wait_idle\n"                                   // 10: frames 0..7 after the alpha edit
        "save \"" + saved + "\"\n"                      // 11
        "expect_status saved\n"                         // 12
        "dump_state \"" + state + "\"\n"                // 13
        "dump_frame \"" + frame + "\"\n"                // 14
        "screenshot \"" + shot + "\"\n"                 // 15
        "quit\n";                                       // 16
    const ProcessRun r = run_editor_script(dir, "script.txt", script,
                                           "cornell --sync-validation --viewport 272x204 --progressive 1 --set gi=direct --set vpl.count=10000"
                                           " --set direct.area_samples=4"
                                           " --frame-log " + log);
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_EQ(r.output.find("validation"), std::string::npos) << r.output;

    // The saved scene reloads with the moved light and the new settings...
    auto scene = rt::load_scene_file(saved);
    ASSERT_TRUE(scene.ok()) << scene.error().message;
    ecs::Entity light = ecs::null;
    scene->registry.each_entity([&](ecs::Entity e) {
        const rt::Name* n = scene->registry.try_get<rt::Name>(e);
        if (n && n->value == "ceiling-light") light = e;
    });
    ASSERT_NE(light, ecs::null);
    const auto* t = scene->registry.try_get<ecs::Transform>(light);
    ASSERT_NE(t, nullptr);
    EXPECT_NEAR(t->position.x, 0.25f, 1e-6f);
    EXPECT_NEAR(t->position.y, 0.5482f, 1e-4f);   // the other coordinates are untouched
    EXPECT_NEAR(t->position.z, 0.2795f, 1e-4f);
    EXPECT_DOUBLE_EQ(scene->settings.real("lgh.alpha"), 0.5);
    EXPECT_EQ(scene->settings.choice("gi"), "lgh");
    // ...and to the same ECS state as the editor held when it saved: every field of every component of every
    // entity, and the settings (1e-5: rotations are stored as Euler angles in degrees).
    const nlohmann::json editor_state = read_json(state);
    ASSERT_TRUE(editor_state.contains("state")) << state;
    const nlohmann::json reloaded = dump_of_file(saved);
    std::string where;
    EXPECT_TRUE(near_equal(editor_state.at("state"), reloaded, 1e-5, where)) << "first difference at " << where;
    EXPECT_GE(editor_state.at("state").at("entities").size(), 5u);

    // The frame log: per frame the script line it was rendered under, its passes and what it imported.
    const auto frames = read_log(log);
    ASSERT_FALSE(frames.empty());
    // Settled before the move (lines 3-4): the last frame imported the LGH and the VPLs.
    const nlohmann::json* before = nullptr;
    for (const auto& f : frames)
        if (line_of(f) >= 3 && line_of(f) <= 4 && f.at("settings").at("gi") == "lgh") before = &f;
    ASSERT_NE(before, nullptr);
    EXPECT_EQ(lgh_rebuilt(*before), 0) << before->dump();
    EXPECT_TRUE(contains(before->at("imported"), "lgh")) << before->dump();
    EXPECT_TRUE(contains(before->at("imported"), "vpls")) << before->dump();
    // The first frame after the move (line 5-6) regenerated the VPLs and rebuilt the LGH.
    const nlohmann::json* moved = nullptr;
    for (const auto& f : frames)
        if (!moved && line_of(f) >= 5 && line_of(f) <= 6) moved = &f;
    ASSERT_NE(moved, nullptr);
    EXPECT_EQ(lgh_rebuilt(*moved), 1) << moved->dump();
    EXPECT_FALSE(contains(moved->at("imported"), "lgh")) << moved->dump();
    EXPECT_FALSE(contains(moved->at("imported"), "vpls")) << moved->dump();
    // Alpha (line 8-10) changes the splat only: the LGH is imported, and the frame used the new alpha.
    const nlohmann::json* alpha = nullptr;
    int alpha_frames = 0;
    for (const auto& f : frames)
        if (line_of(f) >= 8 && line_of(f) <= 10 && f.at("settings").at("lgh.alpha") == "0.5") {
            if (!alpha) alpha = &f;
            ++alpha_frames;
        }
    ASSERT_NE(alpha, nullptr);
    EXPECT_EQ(lgh_rebuilt(*alpha), 0) << alpha->dump();
    EXPECT_TRUE(contains(alpha->at("imported"), "lgh")) << alpha->dump();
    EXPECT_EQ(alpha_frames, k_golden_frames);   // the refinement after the last edit: frames 0..N-1
    EXPECT_EQ(editor_state.at("editor").at("sequence_frame").get<int>(), k_golden_frames);

    // The screenshot is the whole window, with the rendered frame in the viewport.
    auto image = rt::read_image(shot);
    ASSERT_TRUE(image.ok()) << image.error().message;
    EXPECT_EQ(image->width, 1152);
    EXPECT_EQ(image->height, 648);

    // The golden: the offline render of the saved scene, same size and frame count.
    const auto& vp = editor_state.at("editor").at("viewport");
    const int vx = vp[0], vy = vp[1], vw = vp[2], vh = vp[3];
    const std::string offline = dir + "/offline";
    const ProcessRun o = run_process(std::string(GRIDLIGHT_CLI) + " render --validation --scene " + saved + " --size " +
                                     std::to_string(vw) + "x" + std::to_string(vh) + " --frames " +
                                     std::to_string(k_golden_frames) + " --out " + offline);
    ASSERT_EQ(o.code, 0) << o.output;
    auto expected = rt::golden::read_frame_images(offline + ".exr", offline + ".png");
    ASSERT_TRUE(expected.ok()) << expected.error().message;
    auto editor_frame = rt::golden::read_frame_images(frame + ".exr", frame + ".png");
    ASSERT_TRUE(editor_frame.ok()) << editor_frame.error().message;
    // The display side is the screenshot's viewport region (what the user saw); the linear side is the frame the
    // editor rendered (a screenshot has no linear values). Both quantised as goldens are stored.
    std::string png_error;
    const rt::Image window = read_png_code_values(shot, png_error);
    ASSERT_TRUE(png_error.empty()) << png_error;
    const rt::Image viewport = crop(window, vx, vy, vw, vh);
    const rt::golden::FrameImages actual = rt::golden::make_frame_images(editor_frame->hdr, viewport);
    const rt::golden::FrameImages want = rt::golden::make_frame_images(expected->hdr, expected->ldr);
    // The screenshot's viewport is the editor's own display image, pixel for pixel.
    EXPECT_TRUE(rt::golden::same_rgb_bits(actual.ldr, rt::golden::make_frame_images(editor_frame->hdr, editor_frame->ldr).ldr));
    const rt::golden::Tolerances tol = golden_tolerances();
    auto cmp = rt::golden::compare_frames(actual, want, tol);
    ASSERT_TRUE(cmp.ok()) << cmp.error().message;
    std::string failures;
    for (const auto& f : cmp->failures) failures += "\n  " + f;
    EXPECT_TRUE(cmp->pass) << rt::golden::describe(*cmp, tol) << failures;
    std::printf("viewport vs gridlight render: %s (%s)\n", cmp->exact ? "bit-exact" : "within tolerance",
                rt::golden::describe(*cmp, tol).c_str());
}

}  // namespace
