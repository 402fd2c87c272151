#include "editor/script.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "editor/editor_state.h"
#include "editor/widgets.h"

namespace editor {

namespace {

rt::Result<std::vector<std::string>> split_words(const std::string& line, const std::string& where) {
    std::vector<std::string> words;
    size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        if (i >= line.size() || line[i] == '#') break;
        std::string w;
        if (line[i] == '"') {
            const size_t end = line.find('"', i + 1);
            if (end == std::string::npos) return rt::Error{rt::str(where, ": unterminated quote")};
            w = line.substr(i + 1, end - i - 1);
            i = end + 1;
        } else {
            while (i < line.size() && line[i] != ' ' && line[i] != '\t') w += line[i++];
        }
        words.push_back(std::move(w));
    }
    return words;
}

struct VerbSpec {
    const char* verb;
    size_t args;
};
constexpr VerbSpec k_verbs[] = {{"click", 1}, {"select", 1},     {"set", 2},           {"stage", 1},
                                {"save", 1},  {"wait_idle", 0},  {"frames", 1},        {"screenshot", 1},
                                {"quit", 0},  {"expect_status", 1}};

// UI frames a click waits for its widget to appear.
constexpr long long k_find_frames = 10;

}  // namespace

rt::Result<std::vector<ScriptCommand>> parse_script(const std::string& text, const std::string& where) {
    std::vector<ScriptCommand> out;
    std::istringstream in(text);
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
        ++n;
        const std::string at = rt::str(where, ":", n);
        GL_TRY_ASSIGN(std::vector<std::string> words, split_words(line, at));
        if (words.empty()) continue;
        const VerbSpec* spec = nullptr;
        for (const auto& v : k_verbs)
            if (words[0] == v.verb) spec = &v;
        if (!spec) return rt::Error{rt::str(at, ": unknown command '", words[0], "'")};
        if (words.size() - 1 != spec->args)
            return rt::Error{rt::str(at, ": '", words[0], "' takes ", spec->args, " argument(s), got ", words.size() - 1)};
        if (words[0] == "frames") {
            char* end = nullptr;
            const long long v = std::strtoll(words[1].c_str(), &end, 10);
            if (!end || *end || v < 1 || v > 100000) return rt::Error{rt::str(at, ": frames: '", words[1], "' is not a count in 1..100000")};
        }
        out.push_back({n, words[0], {words.begin() + 1, words.end()}});
    }
    return out;
}

rt::Result<std::vector<ScriptCommand>> load_script(const std::string& path) {
    std::ifstream f(path);
    if (!f) return rt::Error{rt::str(path, ": cannot open the script")};
    std::stringstream ss;
    ss << f.rdbuf();
    return parse_script(ss.str(), path);
}

void ScriptPlayer::click(const std::string& id) {
    events_.push_back({Kind::move, id});
    events_.push_back({Kind::down});
    events_.push_back({Kind::up});
}

void ScriptPlayer::type_into(const std::string& id, const std::string& text) {
    click(id);
    events_.push_back({Kind::key_down, "", GLFW_KEY_A, true});   // select all
    events_.push_back({Kind::key_up, "", GLFW_KEY_A, true});
    events_.push_back({Kind::chars, text});
    events_.push_back({Kind::key_down, "", GLFW_KEY_ENTER});
    events_.push_back({Kind::key_up, "", GLFW_KEY_ENTER});
}

rt::Status ScriptPlayer::expand(const ScriptCommand& c) {
    const std::string& v = c.verb;
    if (v == "click") click(c.args[0]);
    else if (v == "select") click("entity:" + c.args[0]);
    else if (v == "stage") click("stage." + c.args[0]);
    else if (v == "set") type_into(c.args[0], c.args[1]);
    else if (v == "save") {
        type_into("file.path", c.args[0]);
        click("file.save");
    } else if (v == "wait_idle") events_.push_back({Kind::wait_idle});
    else if (v == "frames") events_.push_back({Kind::wait_frames, "", 0, false, std::stoll(c.args[0])});
    else if (v == "screenshot") events_.push_back({Kind::screenshot, c.args[0]});
    else if (v == "expect_status") events_.push_back({Kind::expect_status, c.args[0]});
    else if (v == "quit") events_.push_back({Kind::quit});
    else return rt::Error{rt::str("script line ", c.line, ": unknown command '", v, "'")};
    return {};
}

rt::Status ScriptPlayer::step(EditorState& st, ImGuiIO& io) {
    // One event per UI frame, so that ImGui sees every press and release as its own frame.
    while (events_.empty() && next_ < commands_.size()) {
        line_ = commands_[next_].line;
        GL_TRY(expand(commands_[next_++]));
    }
    pending_chars_.clear();
    if (!events_.empty()) {
        Event& e = events_.front();
        bool done = true;
        switch (e.kind) {
        case Kind::move: {
            const WidgetRect* r = widgets().find(e.text);
            if (!r) {
                // A widget can appear a frame after the change that shows it (a selection, the first frame).
                if (++e.count <= k_find_frames) {
                    done = false;
                    break;
                }
                return rt::Error{rt::str("script line ", line_, ": no widget '", e.text, "' on screen")};
            }
            const ImVec2 c = r->centre();
            mouse_x = c.x;
            mouse_y = c.y;
            break;
        }
        case Kind::down: mouse_down_ = true; break;
        case Kind::up: mouse_down_ = false; break;
        case Kind::key_down:
            keys_down_.push_back(e.key);
            ctrl_ = e.ctrl;
            break;
        case Kind::key_up:
            keys_down_.erase(std::remove(keys_down_.begin(), keys_down_.end(), e.key), keys_down_.end());
            ctrl_ = false;
            break;
        case Kind::chars: pending_chars_ = e.text; break;
        case Kind::wait_idle: done = st.idle() && st.have_frame; break;
        case Kind::wait_frames:
            if (!waiting_) {
                waiting_ = true;
                wait_target_ = st.frames_rendered + static_cast<unsigned long long>(e.count);
                st.extra_frames = int(e.count);   // render them even if the refinement is done
            }
            done = st.frames_rendered >= wait_target_;
            if (done) waiting_ = false;
            break;
        case Kind::screenshot: screenshot_ = e.text; break;
        case Kind::expect_status:
            if (st.status.find(e.text) == std::string::npos)
                return rt::Error{rt::str("script line ", line_, ": expected the status to contain '", e.text, "', it is '",
                                         st.status, "'")};
            break;
        case Kind::quit: quit_ = true; break;
        }
        if (done) events_.pop_front();
    }
    apply(io);
    return {};
}

void ScriptPlayer::apply(ImGuiIO& io) const {
    io.MousePos = ImVec2(mouse_x, mouse_y);
    for (bool& b : io.MouseDown) b = false;
    io.MouseDown[0] = mouse_down_;
    for (bool& k : io.KeysDown) k = false;
    for (int k : keys_down_)
        if (k >= 0 && k < int(IM_ARRAYSIZE(io.KeysDown))) io.KeysDown[k] = true;
    io.KeyCtrl = ctrl_;
    io.KeyShift = io.KeyAlt = io.KeySuper = false;
    for (char c : pending_chars_) io.AddInputCharacter(static_cast<unsigned char>(c));
}

std::string ScriptPlayer::take_screenshot_request() {
    std::string s;
    s.swap(screenshot_);
    return s;
}

}  // namespace editor
