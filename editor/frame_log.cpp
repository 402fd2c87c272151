#include "editor/frame_log.h"

#include <nlohmann/json.hpp>

namespace editor {

FrameLog::~FrameLog() {
    if (file_) std::fclose(file_);
}

rt::Status FrameLog::open(const std::string& path) {
    file_ = std::fopen(path.c_str(), "w");
    if (!file_) return rt::Error{rt::str(path, ": cannot write the frame log")};
    return {};
}

void FrameLog::write(unsigned long long frame, int script_line, const render::FrameOutputs& out, const rt::Settings& settings) {
    if (!file_) return;
    nlohmann::json j;
    j["frame"] = frame;
    j["script_line"] = script_line;
    nlohmann::json passes = nlohmann::json::array();
    for (const auto& p : out.passes) passes.push_back({{"name", p.name}, {"gpu_ms", p.gpu_ms}});
    j["passes"] = passes;
    j["culled"] = out.culled;
    j["imported"] = out.imported;
    nlohmann::json counters = nlohmann::json::object();
    for (const auto& [k, v] : out.counters) counters[k] = v;
    j["counters"] = counters;
    j["settings"] = settings.effective_values();
    const std::string line = j.dump() + "\n";
    std::fwrite(line.data(), 1, line.size(), file_);
    std::fflush(file_);
}

}  // namespace editor
