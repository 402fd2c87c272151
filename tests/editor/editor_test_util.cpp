#include "tests/editor/editor_test_util.h"

#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <OpenImageIO/imageio.h>

#include "editor/state_dump.h"
#include "runtime/scene/scene_file.h"

namespace edtest {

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

std::string editor_command(const std::string& args) {
    return std::string("xvfb-run -a -s \"-screen 0 1280x720x24\" ") + GRIDLIGHT_EDITOR + " " + args;
}

ProcessRun run_editor_script(const std::string& dir, const std::string& name, const std::string& script,
                             const std::string& args) {
    const std::string path = dir + "/" + name;
    std::ofstream(path) << script;
    return run_process(editor_command(args + " --script " + path));
}

std::vector<nlohmann::json> read_log(const std::string& path) {
    std::vector<nlohmann::json> frames;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line))
        if (!line.empty()) frames.push_back(nlohmann::json::parse(line));
    return frames;
}

nlohmann::json read_json(const std::string& path) {
    std::ifstream in(path);
    if (!in) return nlohmann::json();
    return nlohmann::json::parse(in, nullptr, false);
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

int line_of(const nlohmann::json& f) { return f.at("script_line").get<int>(); }

bool near_equal(const nlohmann::json& a, const nlohmann::json& b, double tol, std::string& where, const std::string& path) {
    if (a.is_number() && b.is_number()) {
        if (std::fabs(a.get<double>() - b.get<double>()) <= tol) return true;
        where = path + ": " + a.dump() + " vs " + b.dump();
        return false;
    }
    if (a.type() != b.type()) {
        where = path + ": " + a.dump() + " vs " + b.dump();
        return false;
    }
    if (a.is_object()) {
        for (auto it = a.begin(); it != a.end(); ++it) {
            if (!b.contains(it.key())) {
                where = path + "/" + it.key() + ": missing on the right";
                return false;
            }
            if (!near_equal(it.value(), b.at(it.key()), tol, where, path + "/" + it.key())) return false;
        }
        for (auto it = b.begin(); it != b.end(); ++it)
            if (!a.contains(it.key())) {
                where = path + "/" + it.key() + ": missing on the left";
                return false;
            }
        return true;
    }
    if (a.is_array()) {
        if (a.size() != b.size()) {
            where = path + ": sizes " + std::to_string(a.size()) + " vs " + std::to_string(b.size());
            return false;
        }
        for (size_t i = 0; i < a.size(); ++i)
            if (!near_equal(a[i], b[i], tol, where, path + "/" + std::to_string(i))) return false;
        return true;
    }
    if (a == b) return true;
    where = path + ": " + a.dump() + " vs " + b.dump();
    return false;
}

nlohmann::json dump_of_file(const std::string& scene_file) {
    auto scene = rt::load_scene_file(scene_file);
    if (!scene) {
        ADD_FAILURE() << scene.error().message;
        return nlohmann::json();
    }
    return nlohmann::json::parse(editor::dump_ecs_state(*scene));
}

rt::Image read_png_code_values(const std::string& path, std::string& error) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        error = path + ": " + OIIO::geterror();
        return rt::Image();
    }
    const OIIO::ImageSpec spec = in->spec();
    const int nc = spec.nchannels;
    if (spec.format.basetype != OIIO::TypeDesc::UINT8 || nc < 3) {
        error = path + ": not an 8-bit RGB(A) PNG";
        return rt::Image();
    }
    std::vector<unsigned char> bytes(size_t(spec.width) * spec.height * nc);
    if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::UINT8, bytes.data())) {
        error = path + ": " + in->geterror();
        return rt::Image();
    }
    rt::Image im(spec.width, spec.height);
    for (size_t i = 0; i < im.pixel_count(); ++i) {
        for (int k = 0; k < 3; ++k) im.rgba[i * 4 + k] = float(bytes[i * nc + k]) / 255.0f;
        im.rgba[i * 4 + 3] = 1.0f;
    }
    return im;
}

std::string file_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return "";
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

}  // namespace edtest
