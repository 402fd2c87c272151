// The editor end to end: a script drives the UI through injected input (select the ceiling light, type a new
// position, switch gi to lgh, type a new alpha, save, screenshot) in a real window under xvfb-run with the
// validation layer and synchronization validation on (any message fails). It starts in gi=direct so that the
// click on gi=lgh is a change. The saved scene must reload with the moved light and the new alpha, and the
// frame log must show the LGH imported while nothing changed, rebuilt after the light moved, and not rebuilt after an
// alpha change (alpha only changes the splat).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include "ecs/components/transform.h"
#include "runtime/image.h"
#include "runtime/scene/scene_file.h"
#include "tests/support/test_paths.h"

namespace {

struct ProcessRun {
    int code = -1;
    std::string output;
};

ProcessRun run_process(const std::string& cmd) {
    ProcessRun r;
    FILE* p = popen((cmd + " 2>&1").c_str(), "r");
    if (!p) return r;
    std::array<char, 4096> buf;
    size_t n;
    while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
    const int status = pclose(p);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

std::vector<nlohmann::json> read_log(const std::string& path) {
    std::vector<nlohmann::json> frames;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line))
        if (!line.empty()) frames.push_back(nlohmann::json::parse(line));
    return frames;
}

bool contains(const nlohmann::json& list, const std::string& s) {
    for (const auto& x : list)
        if (x.get<std::string>() == s) return true;
    return false;
}

int lgh_rebuilt(const nlohmann::json& frame) {
    const auto& c = frame.at("counters");
    return c.contains("lgh.rebuilt") ? int(c.at("lgh.rebuilt").get<double>()) : -1;
}

TEST(EditorScript, MoveLightChangeAlphaSave) {
    const std::string dir = test::temp_dir();
    const std::string saved = dir + "/saved.json", shot = dir + "/shot.png", log = dir + "/frames.jsonl";
    // Line numbers matter: the frame log names the script line each frame was rendered under.
    const std::string script =
        "wait_idle\n"                                   // 1
        "click settings.gi.lgh\n"                       // 2
        "wait_idle\n"                                   // 3
        "select ceiling-light\n"                        // 4
        "set transform.position.x 0.25\n"               // 5
        "wait_idle\n"                                   // 6
        "set settings.lgh.alpha 0.5\n"                  // 7
        "wait_idle\n"                                   // 8
        "save \"" + saved + "\"\n"                      // 9
        "expect_status saved\n"                         // 10
        "screenshot \"" + shot + "\"\n"                 // 11
        "quit\n";                                       // 12
    const std::string script_path = dir + "/script.txt";
    std::ofstream(script_path) << script;

    const ProcessRun r = run_process(std::string("xvfb-run -a -s \"-screen 0 1280x720x24\" ") + GRIDLIGHT_EDITOR +
                      " cornell --sync-validation --progressive 1 --set gi=direct --set vpl.count=10000 --script " + script_path +
                      " --frame-log " + log);
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_EQ(r.output.find("validation"), std::string::npos) << r.output;

    // The saved scene reloads with the moved light and the new settings.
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

    // The frame log: per frame the script line it was rendered under, its passes and what it imported.
    const auto frames = read_log(log);
    ASSERT_FALSE(frames.empty());
    auto line_of = [](const nlohmann::json& f) { return f.at("script_line").get<int>(); };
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
    // Alpha (line 7-8) changes the splat only: the LGH is imported, and the frame used the new alpha.
    const nlohmann::json* alpha = nullptr;
    for (const auto& f : frames)
        if (!alpha && line_of(f) >= 7 && line_of(f) <= 8) alpha = &f;
    ASSERT_NE(alpha, nullptr);
    EXPECT_EQ(alpha->at("settings").at("lgh.alpha"), "0.5") << alpha->dump();
    EXPECT_EQ(lgh_rebuilt(*alpha), 0) << alpha->dump();
    EXPECT_TRUE(contains(alpha->at("imported"), "lgh")) << alpha->dump();

    // The screenshot is the whole window, with the rendered frame in the viewport.
    auto image = rt::read_image(shot);
    ASSERT_TRUE(image.ok()) << image.error().message;
    EXPECT_EQ(image->width, 1152);
    EXPECT_EQ(image->height, 648);
}

}  // namespace
