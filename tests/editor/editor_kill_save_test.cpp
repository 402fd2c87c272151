// Killing the editor during a save leaves the previous file intact. The save is "write <path>.saving.json, then
// rename it over <path>"; the script command `save_hold` (a test hook only a script can arm) stops the save
// between the two and announces it in "<path>.held" with the editor's pid, so the SIGKILL lands mid-save
// deterministically: after the new scene was completely written to the temporary file, before the rename.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "ecs/components/transform.h"
#include "runtime/scene/scene_file.h"
#include "tests/editor/editor_test_util.h"
#include "tests/support/test_paths.h"

namespace {

using namespace edtest;

glm::vec3 light_position(const rt::Scene& s) {
    glm::vec3 p(-100.0f);
    s.registry.each_entity([&](ecs::Entity e) {
        const rt::Name* n = s.registry.try_get<rt::Name>(e);
        if (n && n->value == "ceiling-light") p = s.registry.get<ecs::Transform>(e).position;
    });
    return p;
}

TEST(EditorKillDuringSave, PreviousFileSurvives) {
    const std::string dir = test::temp_dir();
    const std::string path = dir + "/scene.json", held = path + ".held", script = dir + "/script.txt";
    // The previous file: the built-in cornell box as a scene file.
    {
        auto base = rt::load_scene("cornell");
        ASSERT_TRUE(base.ok()) << base.error().message;
        ASSERT_TRUE(rt::save_scene_file(*base, path).ok());
    }
    const std::string before = file_bytes(path);
    ASSERT_FALSE(before.empty());
    const nlohmann::json before_state = dump_of_file(path);

    std::ofstream(script) << "wait_idle\n"
                             "select ceiling-light\n"
                             "set transform.position.x 0.125\n"
                             "save_hold \"" + path + "\"\n"
                             "quit\n";
    // The editor edits the scene and saves it over the same file; run it in the background.
    const std::string cmd = editor_command(path + " --validation --viewport 272x204 --progressive 0 --set gi=direct --script " + script) +
                            " > " + dir + "/editor.log 2>&1";
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    // Wait for the hold (a bound only so that a broken editor fails instead of hanging the test).
    pid_t editor_pid = 0;
    std::string temp;
    for (int i = 0; i < 1200 && editor_pid == 0; ++i) {
        std::ifstream m(held);
        if (m >> editor_pid >> temp) break;
        editor_pid = 0;
        int status = 0;
        if (waitpid(child, &status, WNOHANG) == child) break;   // ended without holding
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    ASSERT_GT(editor_pid, 0) << "the editor never reached the held save:\n" << file_bytes(dir + "/editor.log");

    // Mid-save: the temporary file holds the complete new scene, the target is still the old one.
    auto pending = rt::load_scene_file(temp);
    ASSERT_TRUE(pending.ok()) << pending.error().message;
    EXPECT_NEAR(light_position(*pending).x, 0.125f, 1e-6f);
    EXPECT_EQ(file_bytes(path), before);

    ASSERT_EQ(kill(editor_pid, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    EXPECT_FALSE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the editor was killed: the run cannot succeed";

    // The previous file survived byte for byte and still loads to the same state; the new scene never replaced it.
    EXPECT_EQ(file_bytes(path), before);
    const nlohmann::json after_state = dump_of_file(path);
    EXPECT_EQ(after_state, before_state);
    auto reloaded = rt::load_scene_file(path);
    ASSERT_TRUE(reloaded.ok()) << reloaded.error().message;
    EXPECT_NEAR(light_position(*reloaded).x, light_position(*rt::load_scene("cornell")).x, 1e-6f);
}

// Without the hook the same save completes: the file is replaced and no temporary file is left behind.
TEST(EditorKillDuringSave, NormalSaveReplacesTheFile) {
    const std::string dir = test::temp_dir();
    const std::string path = dir + "/scene.json";
    {
        auto base = rt::load_scene("cornell");
        ASSERT_TRUE(base.ok()) << base.error().message;
        ASSERT_TRUE(rt::save_scene_file(*base, path).ok());
    }
    const ProcessRun r = run_editor_script(dir, "script.txt",
                                           "wait_idle\n"
                                           "select ceiling-light\n"
                                           "set transform.position.x 0.125\n"
                                           "save \"" + path + "\"\n"
                                           "expect_status saved\n"
                                           "quit\n",
                                           path + " --validation --viewport 272x204 --progressive 0 --set gi=direct");
    ASSERT_EQ(r.code, 0) << r.output;
    auto saved = rt::load_scene_file(path);
    ASSERT_TRUE(saved.ok()) << saved.error().message;
    EXPECT_NEAR(light_position(*saved).x, 0.125f, 1e-6f);
    EXPECT_FALSE(std::filesystem::exists(path + ".saving.json"));
    EXPECT_FALSE(std::filesystem::exists(path + ".held"));
}

}  // namespace
