// The gridlight command line on bad input: one clear message naming the file, field and reason, exit code 1
// (2 for usage errors), and no output file written. Also: a good render writes both images.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

#include "tests/support/test_paths.h"

namespace {

struct CliRun {
    int code = -1;
    std::string output;  // stdout + stderr
};

CliRun run(const std::string& args) {
    CliRun r;
    const std::string cmd = std::string(GRIDLIGHT_CLI) + " " + args + " 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) return r;
    std::array<char, 4096> buf;
    size_t n;
    while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
    const int status = pclose(p);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

std::string write_file(const std::string& dir, const std::string& name, const std::string& text) {
    const std::string path = dir + "/" + name;
    std::ofstream(path) << text;
    return path;
}

void expect_failure(const CliRun& r, int code, std::initializer_list<const char*> must_mention) {
    EXPECT_EQ(r.code, code) << r.output;
    for (const char* s : must_mention) EXPECT_NE(r.output.find(s), std::string::npos) << "missing '" << s << "' in: " << r.output;
    EXPECT_EQ(r.output.find("nan"), std::string::npos) << r.output;
}

TEST(Cli, RenderWritesExrAndPng) {
    const std::string dir = test::temp_dir();
    CliRun r = run("render --scene furnace --size 16x16 --backend cpu --out " + dir + "/f");
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_TRUE(std::filesystem::exists(dir + "/f.exr"));
    EXPECT_TRUE(std::filesystem::exists(dir + "/f.png"));
}

TEST(Cli, MissingSceneFile) {
    const std::string dir = test::temp_dir();
    expect_failure(run("render --backend cpu --scene " + dir + "/none.json --out " + dir + "/x"), 1, {"none.json"});
    EXPECT_FALSE(std::filesystem::exists(dir + "/x.exr"));
}

TEST(Cli, MalformedJson) {
    const std::string dir = test::temp_dir();
    const std::string f = write_file(dir, "bad.json", "{ \"builtin\": \"cornell\", ");
    expect_failure(run("render --backend cpu --scene " + f + " --out " + dir + "/x"), 1, {"bad.json"});
    EXPECT_FALSE(std::filesystem::exists(dir + "/x.exr"));
}

TEST(Cli, UnknownLightType) {
    const std::string dir = test::temp_dir();
    const std::string f = write_file(dir, "s.json", R"({"builtin": "cornell", "lights": [{"name": "l", "type": "laser",
        "position": [0, 1, 0], "intensity": [1, 1, 1]}]})");
    expect_failure(run("render --backend cpu --scene " + f + " --out " + dir + "/x"), 1, {"s.json", "lights[0]", "laser"});
}

TEST(Cli, NegativeIntensity) {
    const std::string dir = test::temp_dir();
    const std::string f = write_file(dir, "s.json", R"({"builtin": "cornell", "lights": [{"name": "l", "type": "point",
        "position": [0, 1, 0], "intensity": [1, -2, 1]}]})");
    expect_failure(run("render --backend cpu --scene " + f + " --out " + dir + "/x"), 1, {"s.json", "intensity"});
}

TEST(Cli, IntensityTooLargeForAFloat) {
    const std::string dir = test::temp_dir();
    const std::string f = write_file(dir, "s.json", R"({"builtin": "cornell", "lights": [{"name": "l", "type": "point",
        "position": [0, 1, 0], "intensity": 1e300}]})");
    expect_failure(run("render --backend cpu --scene " + f + " --out " + dir + "/x"), 1, {"s.json", "intensity"});
}

TEST(Cli, UnknownBuiltinScene) {
    expect_failure(run("render --backend cpu --scene no-such-scene"), 1, {"no-such-scene"});
}

TEST(Cli, UsageErrorsExitWithTwo) {
    expect_failure(run("render --size 0x10"), 2, {"--size"});
    expect_failure(run("render --size 100000x100000"), 2, {"--size"});
    expect_failure(run("render --set lgh.alpah=2"), 2, {"lgh.alpah"});
    expect_failure(run("render --set shadow.samples=99"), 2, {"shadow.samples"});
    expect_failure(run("render --no-such-option"), 2, {"--no-such-option"});
    expect_failure(run("render --backend quantum"), 2, {"quantum"});
    expect_failure(run("no-such-command"), 2, {"no-such-command"});
}

TEST(Cli, UnwritableOutput) {
    expect_failure(run("render --backend cpu --scene furnace --size 8x8 --out /proc/no/such/dir/x"), 1, {"/proc/no/such/dir"});
}

TEST(Cli, HelpOnEverySubcommand) {
    for (const char* c : {"render", "plan", "compare", "bench"}) {
        CliRun r = run(std::string(c) + " --help");
        EXPECT_EQ(r.code, 0) << c;
        EXPECT_NE(r.output.find("usage: gridlight"), std::string::npos) << c;
    }
}

// A small report end to end under the validation layer: an independent-frame configuration, a temporal sequence
// and brute force, each with a finite error against the path tracer, in the CSV and the JSON.
TEST(Cli, ReportRunsASweepWithATemporalSequence) {
    const std::string dir = test::temp_dir();
    const std::string sweep = write_file(dir, "sweep.json", R"({"configs": [
        {"name": "lgh", "method": "lgh", "settings": {"vpl.count": 400, "shadow.samples": 1}},
        {"name": "lgh t3", "method": "lgh", "settings": {"vpl.count": 400, "shadow.samples": 1}, "frames": 3},
        {"name": "ir", "method": "ir", "settings": {"vpl.count": 400}}]})");
    CliRun r = run("report error-vs-time --validation --no-plot --size 16x16 --spp 16 --frames 1 --sweep " + sweep +
                   " --out " + dir + "/r");
    ASSERT_EQ(r.code, 0) << r.output;
    std::ifstream in(dir + "/r/results.json");
    std::stringstream text;
    text << in.rdbuf();
    const std::string j = text.str();
    EXPECT_NE(j.find("\"name\": \"lgh t3\""), std::string::npos) << j;
    EXPECT_NE(j.find("\"frames\": 3"), std::string::npos) << j;
    EXPECT_EQ(j.find("nan"), std::string::npos) << j;
    std::ifstream csv(dir + "/r/results.csv");
    std::string line;
    int rows = -1;
    while (std::getline(csv, line)) rows++;
    EXPECT_EQ(rows, 3);
}

// gridlight report error-vs-time rejects a bad sweep file before rendering anything, naming file, config and field.
TEST(Cli, ReportRejectsABadSweepFile) {
    const std::string dir = test::temp_dir();
    const std::string bad_method = write_file(dir, "sweep1.json",
        R"({"configs": [{"name": "a", "method": "lgh"}, {"name": "b", "method": "raytrace"}]})");
    expect_failure(run("report error-vs-time --sweep " + bad_method + " --out " + dir + "/r1"), 1,
                   {"sweep1.json", "configs[1]", "method", "raytrace"});
    const std::string bad_setting = write_file(dir, "sweep2.json",
        R"({"configs": [{"name": "a", "method": "lgh", "settings": {"lgh.alpha": 100}}]})");
    expect_failure(run("report error-vs-time --sweep " + bad_setting + " --out " + dir + "/r2"), 1,
                   {"sweep2.json", "configs[0]", "lgh.alpha"});
    expect_failure(run("report error-vs-time --sweep " + write_file(dir, "sweep3.json", "{\"configs\": 3}")), 1,
                   {"sweep3.json", "configs"});
    const std::string bad_frames = write_file(dir, "sweep4.json",
        R"({"configs": [{"name": "a", "method": "lgh"}, {"name": "t", "method": "lgh", "frames": 0}]})");
    expect_failure(run("report error-vs-time --sweep " + bad_frames + " --out " + dir + "/r4"), 1,
                   {"sweep4.json", "configs[1]", "frames"});
    expect_failure(run("report nonsense"), 2, {"nonsense"});
    EXPECT_FALSE(std::filesystem::exists(dir + "/r1/results.csv"));
    EXPECT_FALSE(std::filesystem::exists(dir + "/r4/results.csv"));
}

}  // namespace
