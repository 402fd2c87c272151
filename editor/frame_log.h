// `--frame-log FILE`: one JSON object per rendered frame (JSON Lines), what the plan panel shows: frame
// index, the script line being replayed, passes with GPU ms, culled passes, imported resources, counters
// and the settings the frame used. Tests read it to check which passes a change made run.
#pragma once
#include <cstdio>
#include <string>

#include "render/frame_outputs.h"
#include "runtime/error.h"
#include "runtime/settings.h"

namespace editor {

class FrameLog {
public:
    FrameLog() = default;
    ~FrameLog();
    FrameLog(const FrameLog&) = delete;
    FrameLog& operator=(const FrameLog&) = delete;

    rt::Status open(const std::string& path);
    bool is_open() const { return file_ != nullptr; }
    void write(unsigned long long frame, int script_line, const render::FrameOutputs& out, const rt::Settings& settings);

private:
    std::FILE* file_ = nullptr;
};

}  // namespace editor
