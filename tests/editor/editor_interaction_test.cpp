// The editor's interactive controls, driven by one script through injected mouse and keyboard input:
//   - pick and drag a light in the viewport: the light is selected, moves in the camera plane (its view depth
//     is unchanged), the VPLs and the LGH are rebuilt, and the drag is one undo step;
//   - fly the camera (W held for 6 UI frames at the script's fixed 1/30 s, right-button mouse look): the camera
//     moves by speed x time along its forward axis and turns by the mouse delta; the frame plan shows the VPLs
//     and the LGH imported, not rebuilt, on every frame of the camera-only change; nothing enters the history;
//   - undo/redo: two edits (a typed position, an alpha), Ctrl+Z twice returns the ECS state (all components and
//     settings) exactly to what it was before them, Ctrl+Y re-applies them one at a time;
//   - F1 shows and hides the help panel listing the shortcuts;
//   - the stage viewer's VPL and grid-light overlays (all levels, one level) and the error heat map against the CPU
//     mirror;
//   - load from the UI: the file field and the Load button replace the scene with the file's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "ecs/components/transform.h"
#include "runtime/image.h"
#include "runtime/scene/scene_file.h"
#include "tests/editor/editor_test_util.h"
#include "tests/support/test_paths.h"

namespace {

using namespace edtest;
using nlohmann::json;

// DESIGN.md §12: mean over pixels and RGB of (a - b)^2 / (b^2 + (0.01 mean(b))^2).
double relmse_of(const rt::Image& a, const rt::Image& b) {
    double mean = 0.0;
    for (size_t i = 0; i < b.pixel_count(); ++i)
        for (int k = 0; k < 3; ++k) mean += b.rgba[i * 4 + k];
    mean /= double(b.pixel_count() * 3);
    const double eps2 = (0.01 * mean) * (0.01 * mean);
    double sum = 0.0;
    for (size_t i = 0; i < b.pixel_count(); ++i)
        for (int k = 0; k < 3; ++k) {
            const double d = double(a.rgba[i * 4 + k]) - b.rgba[i * 4 + k];
            sum += d * d / (double(b.rgba[i * 4 + k]) * b.rgba[i * 4 + k] + eps2);
        }
    return sum / double(b.pixel_count() * 3);
}

// Cheap settings (a small LGH, a short splat radius, few area-light samples): every UI frame of a drag or a
// flight renders a frame.
const std::string k_settings = "--set gi=lgh --set vpl.count=2000 --set lgh.alpha=0.5 --set direct.area_samples=4";

glm::vec3 vec(const json& j) { return glm::vec3(j[0].get<float>(), j[1].get<float>(), j[2].get<float>()); }

const json& transform_of(const json& dump, const std::string& entity) {
    return dump.at("state").at("entities").at(entity).at("Transform");
}

std::string camera_of(const json& dump) { return dump.at("state").at("camera").get<std::string>(); }

// The dump without the camera's transform (navigation is not part of the edited state).
json without_camera_transform(json dump) {
    const std::string cam = camera_of(dump);
    dump.at("state").at("entities").at(cam).erase("Transform");
    return dump.at("state");
}

TEST(EditorInteraction, DragFlyUndoRedoHelpOverlaysLoad) {
    const std::string dir = test::temp_dir();
    const std::string log = dir + "/frames.jsonl";
    // The file the script loads at the end: cornell with the ceiling light lowered and alpha 0.6.
    const std::string load_path = dir + "/to-load.json";
    {
        auto s = rt::load_scene("cornell");
        ASSERT_TRUE(s.ok()) << s.error().message;
        s->registry.each_entity([&](ecs::Entity e) {
            const rt::Name* n = s->registry.try_get<rt::Name>(e);
            if (n && n->value == "ceiling-light")
                s->registry.patch<ecs::Transform>(e, [](ecs::Transform& t) { t.position.y -= 0.1f; });
        });
        ASSERT_TRUE(s->settings.set("lgh.alpha", "0.6").ok());
        ASSERT_TRUE(rt::save_scene_file(*s, load_path).ok());
    }
    auto d = [&](int i) { return dir + "/s" + std::to_string(i) + ".json"; };
    const std::string frame = dir + "/editor-frame";
    const std::string script =
        "wait_idle\n"                                   // 1
        "click stage.error_map\n"                       // 2: the heat map against the CPU mirror
        "dump_state " + d(9) + "\n"                     // 3
        "dump_frame " + frame + "\n"                    // 4
        "click stage.error_map\n"                       // 5
        "dump_state " + d(0) + "\n"                     // 6
        "drag light:ceiling-light 40 0\n"               // 7: pick the light's marker, drag it 40 px right
        "wait_idle\n"                                   // 8
        "dump_state " + d(1) + "\n"                     // 9
        "hold w 6\n"                                    // 10: fly forward 6 UI frames
        "look 40 0\n"                                   // 11: turn right
        "wait_idle\n"                                   // 12
        "dump_state " + d(2) + "\n"                     // 13
        "set transform.position.x 0.3\n"                // 14: the selected (dragged) light
        "wait_idle\n"                                   // 15
        "set settings.lgh.alpha 0.4\n"                  // 16
        "wait_idle\n"                                   // 17
        "dump_state " + d(3) + "\n"                     // 18
        "key ctrl+z\n"                                  // 19
        "key ctrl+z\n"                                  // 20
        "wait_idle\n"                                   // 21
        "dump_state " + d(4) + "\n"                     // 22
        "key ctrl+y\n"                                  // 23
        "wait_idle\n"                                   // 24
        "dump_state " + d(5) + "\n"                     // 25
        "key ctrl+y\n"                                  // 26
        "wait_idle\n"                                   // 27
        "dump_state " + d(6) + "\n"                     // 28
        "key f1\n"                                      // 29
        "expect_widget help.shortcuts\n"                // 30
        "key f1\n"                                      // 31
        "expect_no_widget help.shortcuts\n"             // 32
        "stage vpls\n"                                  // 33
        "wait_idle\n"                                   // 34
        "dump_state " + d(7) + "\n"                     // 35
        "stage lgh\n"                                   // 36
        "wait_idle\n"                                   // 37
        "dump_state " + d(8) + "\n"                     // 38
        "set stage.level 3\n"                           // 39: one level of the hierarchy only
        "dump_state " + d(11) + "\n"                    // 40
        "stage final\n"                                 // 41
        "load \"" + load_path + "\"\n"                  // 42
        "expect_status loaded\n"                        // 43
        "wait_idle\n"                                   // 44
        "dump_state " + d(10) + "\n"                    // 45
        "quit\n";                                       // 46
    const ProcessRun r = run_editor_script(dir, "script.txt", script,
                                           "cornell --sync-validation --viewport 272x204 --progressive 1 " + k_settings +
                                               " --frame-log " + log);
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_EQ(r.output.find("validation"), std::string::npos) << r.output;
    std::vector<json> s;
    for (int i = 0; i <= 11; ++i) {
        s.push_back(read_json(d(i)));
        ASSERT_TRUE(s.back().contains("state")) << d(i);
    }
    const auto frames = read_log(log);
    ASSERT_FALSE(frames.empty());
    const std::string cam = camera_of(s[0]);

    // Drag: selected, moved in the camera plane (same depth along the camera's forward axis), to the right.
    EXPECT_EQ(s[1].at("editor").at("selected"), "ceiling-light");
    const glm::vec3 p0 = vec(transform_of(s[0], "ceiling-light").at("position"));
    const glm::vec3 p1 = vec(transform_of(s[1], "ceiling-light").at("position"));
    const glm::vec3 cam_fwd = vec(transform_of(s[0], cam).at("forward"));
    const glm::vec3 cam_up = vec(transform_of(s[0], cam).at("up"));
    const glm::vec3 cam_right = glm::normalize(glm::cross(cam_fwd, cam_up));
    const glm::vec3 moved = p1 - p0;
    EXPECT_GT(glm::length(moved), 0.01f) << "the drag did not move the light";
    EXPECT_NEAR(glm::dot(moved, cam_fwd), 0.0f, 1e-4f) << "the light left the camera plane";
    EXPECT_GT(glm::dot(moved, cam_right), 0.99f * glm::length(moved)) << "a drag to the right moves the light right";
    EXPECT_EQ(s[1].at("editor").at("undo").get<int>(), s[0].at("editor").at("undo").get<int>() + 1);
    const json* dragged = nullptr;
    for (const auto& f : frames)
        if (!dragged && line_of(f) >= 7 && line_of(f) <= 8) dragged = &f;
    ASSERT_NE(dragged, nullptr);
    EXPECT_EQ(lgh_rebuilt(*dragged), 1) << dragged->dump();

    // Fly: 6 frames x 1/30 s x 1 m/s = 0.2 m along the forward axis, then a turn of 40 px x 0.004 rad/px to the
    // right (yaw decreases); the edited state is untouched and the history did not grow.
    const glm::vec3 c1 = vec(transform_of(s[1], cam).at("position"));
    const glm::vec3 c2 = vec(transform_of(s[2], cam).at("position"));
    const glm::vec3 f1 = vec(transform_of(s[1], cam).at("forward"));
    const glm::vec3 f2 = vec(transform_of(s[2], cam).at("forward"));
    EXPECT_NEAR(glm::length(c2 - c1), 0.2f, 1e-4f);
    EXPECT_NEAR(glm::dot(glm::normalize(c2 - c1), f1), 1.0f, 1e-4f);
    const float yaw1 = std::atan2(-f1.x, -f1.z), yaw2 = std::atan2(-f2.x, -f2.z);
    float turn = yaw2 - yaw1;
    if (turn > 3.14159265f) turn -= 6.2831853f;   // the yaw wraps at +-pi (cornell's camera looks along +z)
    if (turn < -3.14159265f) turn += 6.2831853f;
    EXPECT_NEAR(turn, -0.16f, 1e-3f);
    EXPECT_NEAR(f2.y, f1.y, 1e-4f);
    EXPECT_EQ(without_camera_transform(s[2]), without_camera_transform(s[1]));
    EXPECT_EQ(s[2].at("editor").at("undo"), s[1].at("editor").at("undo"));
    // The camera-only change rendered frames that imported the VPLs and the LGH: no rebuild.
    int camera_frames = 0;
    for (const auto& f : frames) {
        if (line_of(f) < 10 || line_of(f) > 12) continue;
        ++camera_frames;
        EXPECT_EQ(lgh_rebuilt(f), 0) << f.dump();
        EXPECT_TRUE(contains(f.at("imported"), "lgh")) << f.dump();
        EXPECT_TRUE(contains(f.at("imported"), "vpls")) << f.dump();
    }
    EXPECT_GE(camera_frames, 6 + 4);   // every UI frame of the flight and the turn changed the camera and rendered

    // Undo/redo: two undos return to s2 exactly (every component, the settings); redo re-applies one edit, then both.
    const glm::vec3 p3 = vec(transform_of(s[3], "ceiling-light").at("position"));
    EXPECT_FLOAT_EQ(p3.x, 0.3f);
    EXPECT_EQ(s[3].at("state").at("settings").at("lgh.alpha"), "0.4");
    EXPECT_EQ(s[3].at("editor").at("undo").get<int>(), s[2].at("editor").at("undo").get<int>() + 2);
    EXPECT_EQ(s[4].at("state"), s[2].at("state"));
    EXPECT_EQ(s[4].at("editor").at("redo").get<int>(), 2);
    EXPECT_FLOAT_EQ(vec(transform_of(s[5], "ceiling-light").at("position")).x, 0.3f);
    EXPECT_EQ(s[5].at("state").at("settings"), s[2].at("state").at("settings"));
    EXPECT_EQ(s[6].at("state"), s[3].at("state"));
    EXPECT_EQ(s[6].at("editor").at("redo").get<int>(), 0);
    // Undoing the alpha change (line 19) re-splats only.
    const json* undo_alpha = nullptr;
    for (const auto& f : frames)
        if (!undo_alpha && line_of(f) == 19) undo_alpha = &f;
    ASSERT_NE(undo_alpha, nullptr);
    EXPECT_EQ(lgh_rebuilt(*undo_alpha), 0) << undo_alpha->dump();

    // Overlays: every VPL of the frame is in the overlay (the count the frame log reports), and the grid lights.
    double vpl_count = 0.0;
    for (const auto& f : frames)
        if (line_of(f) >= 33 && line_of(f) <= 34) vpl_count = f.at("counters").at("vpl.count").get<double>();
    EXPECT_GT(vpl_count, 500.0);
    EXPECT_EQ(s[7].at("editor").at("overlay_points").get<double>(), vpl_count);
    EXPECT_GT(s[7].at("editor").at("overlay_drawn").get<double>(), 0.25 * vpl_count);
    EXPECT_GT(s[8].at("editor").at("overlay_points").get<double>(), 0.0);
    EXPECT_GT(s[8].at("editor").at("overlay_drawn").get<double>(), 0.0);
    // One level: the same grid lights in the frame, a strict subset of them drawn.
    EXPECT_EQ(s[11].at("editor").at("overlay_points"), s[8].at("editor").at("overlay_points"));
    EXPECT_GT(s[11].at("editor").at("overlay_drawn").get<double>(), 0.0);
    EXPECT_LT(s[11].at("editor").at("overlay_drawn").get<double>(), s[8].at("editor").at("overlay_drawn").get<double>());
    // The heat map is the GPU frame against the CPU mirror of the same snapshot: its relMSE is the one between the
    // editor's frame and the offline CPU-mirror render of the same scene, settings, size and frames (0 and 1).
    EXPECT_TRUE(s[9].at("editor").at("error_map").get<bool>());
    const double relmse = s[9].at("editor").at("error_relmse").get<double>();
    EXPECT_TRUE(std::isfinite(relmse));
    const std::string cpu = dir + "/cpu";
    const ProcessRun c = run_process(std::string(GRIDLIGHT_CLI) +
                                     " render --backend cpu --scene cornell --size 272x204 --frames 2 " + k_settings + " --out " + cpu);
    ASSERT_EQ(c.code, 0) << c.output;
    auto gpu_frame = rt::read_image(frame + ".exr");
    auto cpu_frame = rt::read_image(cpu + ".exr");
    ASSERT_TRUE(gpu_frame.ok() && cpu_frame.ok());
    const double want = relmse_of(*gpu_frame, *cpu_frame);
    EXPECT_NEAR(relmse, want, 1e-4 * std::max(1.0, want));
    EXPECT_GT(relmse, 0.0);   // two implementations: not bit-identical, but the same image (low relMSE)
    EXPECT_LT(relmse, 1.0);

    // Load: the editor now holds the file's state, with an empty history.
    std::string where;
    EXPECT_TRUE(near_equal(s[10].at("state"), dump_of_file(load_path), 1e-5, where)) << where;
    EXPECT_EQ(s[10].at("editor").at("undo").get<int>(), 0);
    EXPECT_EQ(s[10].at("editor").at("scene"), load_path);
}

}  // namespace
