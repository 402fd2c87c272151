// The bad-input catalogue (issue R1): data-driven cases from tests/catalogue/cases.json, each run through the
// built `gridlight` executable in a fresh folder. Every case must end with the expected exit code (1 for bad
// input, 2 for usage errors; never a crash or a hang), print exactly one error line that names where
// (file or option), the field and the reason, and leave the folder exactly as it was (no output file, not
// even a partial or temporary one). cases.json documents the case format.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/catalogue/cli_process.h"
#include "tests/support/test_paths.h"

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

struct Case {
    std::string name, category;
    Json spec;
};

// gtest prints a parameter in test names and failures: the case's name, not its bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::string catalogue_dir() { return test::source_dir() + "/tests/catalogue"; }

std::string read_bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::vector<Case> load_cases() {
    std::vector<Case> out;
    const std::string path = catalogue_dir() + "/cases.json";
    Json doc;
    try {
        doc = Json::parse(read_bytes(path));
    } catch (const Json::exception& e) {
        out.push_back({"cases_json_is_malformed", "", Json{{"error", e.what()}}});
        return out;
    }
    for (const Json& c : doc.at("cases")) out.push_back({c.at("name").get<std::string>(), c.value("category", ""), c});
    return out;
}

const std::vector<Case>& cases() {
    static const std::vector<Case> c = load_cases();
    return c;
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
    for (size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
    return s;
}

// The contents of one input file from its spec (cases.json: "files").
std::string file_contents(const Json& spec) {
    if (spec.is_string()) return spec.get<std::string>();
    std::string bytes;
    if (spec.contains("text")) bytes = spec["text"].get<std::string>();
    else if (spec.contains("json")) bytes = spec["json"].dump(1);
    else if (spec.contains("input")) bytes = read_bytes(catalogue_dir() + "/inputs/" + spec["input"].get<std::string>());
    if (spec.contains("json_patch")) bytes = Json::parse(bytes).patch(spec["json_patch"]).dump(1);
    if (spec.contains("bytes")) {
        for (const Json& b : spec["bytes"]) {
            const size_t at = b.at("offset").get<size_t>();
            const std::string hex = b.at("hex").get<std::string>();
            for (size_t i = 0; i + 1 < hex.size(); i += 2) {
                if (at + i / 2 >= bytes.size()) bytes.resize(at + i / 2 + 1);
                bytes[at + i / 2] = static_cast<char>(std::stoi(hex.substr(i, 2), nullptr, 16));
            }
        }
    }
    if (spec.contains("truncate")) {
        const long long t = spec["truncate"].get<long long>();
        bytes.resize(t >= 0 ? std::min<size_t>(size_t(t), bytes.size()) : bytes.size() - std::min<size_t>(size_t(-t), bytes.size()));
    }
    return bytes;
}

// Every path under `dir` with its size (folders as -1): what a run must leave unchanged.
std::map<std::string, long long> listing(const fs::path& dir) {
    std::map<std::string, long long> out;
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(dir, ec); it != fs::recursive_directory_iterator(); it.increment(ec)) {
        const std::string rel = fs::relative(it->path(), dir, ec).string();
        out[rel] = it->is_directory(ec) ? -1 : static_cast<long long>(it->file_size(ec));
    }
    return out;
}

std::vector<std::string> strings(const Json& v) {
    if (v.is_null()) return {};
    if (v.is_string()) return {v.get<std::string>()};
    return v.get<std::vector<std::string>>();
}

std::string lowercase(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

class Catalogue : public ::testing::TestWithParam<Case> {};

TEST_P(Catalogue, RejectsWithOneMessageAndWritesNothing) {
    const Case& c = GetParam();
    ASSERT_FALSE(c.spec.contains("error")) << c.spec["error"];
    const fs::path dir = test::temp_dir();
    if (c.spec.contains("files")) {
        for (auto& [name, spec] : c.spec["files"].items()) {
            const fs::path p = dir / name;
            fs::create_directories(p.parent_path());
            if (spec.is_object() && spec.value("dir", false)) {
                fs::create_directories(p);
                continue;
            }
            std::ofstream(p, std::ios::binary) << file_contents(spec);
        }
    }
    const auto before = listing(dir);
    // GRIDLIGHT_CATALOGUE_CLI runs the catalogue against another gridlight executable (e.g. a sanitizer build).
    const char* cli = std::getenv("GRIDLIGHT_CATALOGUE_CLI");
    std::vector<std::string> argv = {cli && *cli ? cli : GRIDLIGHT_CLI};
    for (const std::string& a : strings(c.spec.at("args"))) argv.push_back(replace_all(a, "{dir}", dir.string()));
    const test::ProcessResult r = test::run_process(argv, dir.string(), c.spec.value("timeout_s", 120.0));
    const std::string all = r.out + r.err;

    ASSERT_FALSE(r.timed_out) << "hung\n" << all;
    ASSERT_EQ(r.signal, 0) << "crashed with signal " << r.signal << "\n" << all;
    EXPECT_EQ(r.exit_code, c.spec.at("exit").get<int>()) << all;

    // Exactly one line mentions an error, and it says where, which field and why.
    std::vector<std::string> error_lines;
    std::istringstream lines(all);
    for (std::string line; std::getline(lines, line);)
        if (lowercase(line).find("error") != std::string::npos) error_lines.push_back(line);
    ASSERT_EQ(error_lines.size(), 1u) << "expected one error line:\n" << all;
    const std::string& msg = error_lines[0];
    for (const char* key : {"where", "field", "reason"}) {
        const std::vector<std::string> needed = strings(c.spec.value(key, Json()));
        EXPECT_FALSE(needed.empty() && std::string(key) != "field") << "case lacks \"" << key << "\"";
        for (const std::string& s : needed)
            EXPECT_NE(lowercase(msg).find(lowercase(s)), std::string::npos) << key << " '" << s << "' missing in: " << msg;
    }

    // Nothing written, not even a temporary file.
    EXPECT_EQ(listing(dir), before) << "the command changed its folder\n" << all;
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
    std::string n = info.param.name;
    for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    return n;
}

INSTANTIATE_TEST_SUITE_P(BadInput, Catalogue, ::testing::ValuesIn(cases()), case_name);

// The catalogue itself: big enough, unique names, every case complete.
TEST(CatalogueFile, HasAtLeastThirtyWellFormedCases) {
    EXPECT_GE(cases().size(), 30u);
    std::set<std::string> names;
    for (const Case& c : cases()) {
        EXPECT_TRUE(names.insert(case_name(::testing::TestParamInfo<Case>(c, 0))).second) << "duplicate case name " << c.name;
        EXPECT_FALSE(c.category.empty()) << c.name;
        EXPECT_TRUE(c.spec.contains("args") && c.spec.contains("exit")) << c.name;
        const int code = c.spec.value("exit", 0);
        EXPECT_TRUE(code == 1 || code == 2) << c.name;
    }
}

}  // namespace
