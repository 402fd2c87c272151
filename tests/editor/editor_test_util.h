// Shared helpers of the editor tests: running the editor (and `gridlight`) as processes under xvfb-run, reading
// the frame log and the editor's state dumps, comparing dumps field by field.
#pragma once
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runtime/image.h"

namespace edtest {

struct ProcessRun {
    int code = -1;
    std::string output;
};

// Runs `cmd` through the shell, stdout and stderr together.
ProcessRun run_process(const std::string& cmd);

// The editor command line under xvfb-run with a 1152x648 window (the editor's size), validation on.
std::string editor_command(const std::string& args);

// Writes `script` to `dir`/NAME and runs the editor on it; asserts nothing.
ProcessRun run_editor_script(const std::string& dir, const std::string& name, const std::string& script,
                             const std::string& args);

std::vector<nlohmann::json> read_log(const std::string& path);
nlohmann::json read_json(const std::string& path);
bool contains(const nlohmann::json& list, const std::string& s);
int lgh_rebuilt(const nlohmann::json& frame);
int line_of(const nlohmann::json& frame);

// Whether two JSON values are equal with numbers compared to `tolerance` (absolute); `where` collects the first
// difference's JSON path.
bool near_equal(const nlohmann::json& a, const nlohmann::json& b, double tolerance, std::string& where,
                const std::string& path = "");

// A scene's state dump (editor/state_dump.h) as JSON.
nlohmann::json dump_of_file(const std::string& scene_file);

// A PNG's raw 8-bit code values as k/255, RGBA (no sRGB decoding), as golden PNGs are compared.
rt::Image read_png_code_values(const std::string& path, std::string& error);

// Reads a file's bytes ("" when it does not exist).
std::string file_bytes(const std::string& path);

}  // namespace edtest
