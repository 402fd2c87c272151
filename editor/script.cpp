#include "editor/script.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

#include "editor/editor_state.h"
#include "editor/state_dump.h"
#include "editor/widgets.h"
#include "runtime/image.h"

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
constexpr VerbSpec k_verbs[] = {{"click", 1},      {"select", 1},        {"set", 2},         {"stage", 1},
                                {"save", 1},       {"wait_idle", 0},     {"frames", 1},      {"screenshot", 1},
                                {"quit", 0},       {"expect_status", 1}, {"key", 1},         {"hold", 2},
                                {"drag", 3},       {"look", 2},          {"load", 1},        {"expect_widget", 1},
                                {"expect_no_widget", 1}, {"dump_state", 1}, {"dump_frame", 1}, {"save_hold", 1}};

// Mouse moves a drag is split into (one per UI frame, so every frame sees a delta).
constexpr int k_drag_steps = 4;

struct Chord {
    int key = 0;
    bool ctrl = false, shift = false, alt = false;
};

// "ctrl+shift+z", "f1", "w", "enter".
bool parse_chord(const std::string& text, Chord& out) {
    std::string rest = text;
    for (char& c : rest) c = char(std::tolower(static_cast<unsigned char>(c)));
    for (;;) {
        const size_t plus = rest.find('+');
        if (plus == std::string::npos || plus + 1 >= rest.size()) break;
        const std::string mod = rest.substr(0, plus);
        if (mod == "ctrl") out.ctrl = true;
        else if (mod == "shift") out.shift = true;
        else if (mod == "alt") out.alt = true;
        else return false;
        rest = rest.substr(plus + 1);
    }
    if (rest.size() == 1 && rest[0] >= 'a' && rest[0] <= 'z') out.key = GLFW_KEY_A + (rest[0] - 'a');
    else if (rest.size() == 1 && rest[0] >= '0' && rest[0] <= '9') out.key = GLFW_KEY_0 + (rest[0] - '0');
    else if (rest.size() >= 2 && rest.size() <= 3 && rest[0] == 'f' && std::isdigit(static_cast<unsigned char>(rest[1]))) {
        const int n = std::atoi(rest.c_str() + 1);
        if (n < 1 || n > 12) return false;
        out.key = GLFW_KEY_F1 + n - 1;
    } else if (rest == "enter") out.key = GLFW_KEY_ENTER;
    else if (rest == "escape") out.key = GLFW_KEY_ESCAPE;
    else if (rest == "tab") out.key = GLFW_KEY_TAB;
    else if (rest == "space") out.key = GLFW_KEY_SPACE;
    else return false;
    return true;
}

bool parse_number(const std::string& s, double lo, double hi, double& out) {
    char* end = nullptr;
    out = std::strtod(s.c_str(), &end);
    return end && !*end && !s.empty() && out >= lo && out <= hi;
}

std::string entity_name(const rt::Scene& s, ecs::Entity e) {
    if (e == ecs::null || !s.registry.valid(e)) return "";
    if (const rt::Name* n = s.registry.try_get<rt::Name>(e)) return n->value;
    return rt::str("#", ecs::to_index(e));
}

rt::Status write_text(const std::string& path, const std::string& text) {
    std::ofstream f(path);
    if (!f) return rt::Error{rt::str(path, ": cannot write")};
    f << text;
    if (!f) return rt::Error{rt::str(path, ": write failed")};
    return {};
}

rt::Status dump_state(const EditorState& st, const std::string& path) {
    nlohmann::json j;
    j["state"] = nlohmann::json::parse(dump_ecs_state(st.scene));
    nlohmann::json ed;
    ed["selected"] = entity_name(st.scene, st.selected);
    ed["undo"] = st.history.undo_count();
    ed["redo"] = st.history.redo_count();
    ed["viewport"] = {st.view_x, st.view_y, st.view_w, st.view_h};
    ed["frames_rendered"] = st.frames_rendered;
    ed["sequence_frame"] = st.sequence_frame;
    ed["stage"] = st.stage;
    ed["shown_stage"] = st.shown_stage;
    ed["overlay_points"] = st.overlay_points;
    ed["overlay_drawn"] = st.overlay_drawn;
    ed["error_map"] = st.show_error_map && st.error_map_valid;
    ed["error_relmse"] = st.error_relmse;
    ed["status"] = st.status;
    ed["help"] = st.show_help;
    ed["scene"] = st.scene_arg;
    j["editor"] = std::move(ed);
    return write_text(path, j.dump(1));
}

rt::Status dump_frame(const EditorState& st, const std::string& prefix) {
    if (!st.have_frame) return rt::Error{"dump_frame: no frame rendered yet"};
    auto ldr = st.last.images.find("final.ldr");
    if (ldr == st.last.images.end()) return rt::Error{"dump_frame: the last frame has no final.ldr"};
    GL_TRY(rt::write_exr(st.last.final, prefix + ".exr"));
    GL_TRY(rt::write_png_display(ldr->second, prefix + ".png"));
    return {};
}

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
        Chord chord;
        if ((words[0] == "key" || words[0] == "hold") && !parse_chord(words[1], chord))
            return rt::Error{rt::str(at, ": ", words[0], ": '", words[1], "' is not a key chord (e.g. ctrl+z, f1, shift+w)")};
        double num = 0.0;
        if (words[0] == "hold" && !parse_number(words[2], 1, 10000, num))
            return rt::Error{rt::str(at, ": hold: '", words[2], "' is not a frame count in 1..10000")};
        if (words[0] == "drag" || words[0] == "look") {
            const size_t first = words[0] == "drag" ? 2 : 1;
            for (size_t k = first; k < first + 2; ++k)
                if (!parse_number(words[k], -4096, 4096, num))
                    return rt::Error{rt::str(at, ": ", words[0], ": '", words[k], "' is not a pixel offset in -4096..4096")};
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

void ScriptPlayer::drag(const std::string& id, float dx, float dy, bool right) {
    events_.push_back({Kind::move, id});
    events_.push_back({right ? Kind::right_down : Kind::down});
    for (int i = 0; i < k_drag_steps; ++i) {
        Event e{Kind::move_by};
        e.dx = dx / float(k_drag_steps);
        e.dy = dy / float(k_drag_steps);
        events_.push_back(e);
    }
    events_.push_back({right ? Kind::right_up : Kind::up});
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
    else if (v == "key" || v == "hold") {
        Chord ch;
        parse_chord(c.args[0], ch);   // checked by parse_script
        Event down{Kind::key_down, "", ch.key, ch.ctrl};
        down.shift = ch.shift;
        down.alt = ch.alt;
        events_.push_back(down);
        // Down for exactly N UI frames: the press frame and N - 1 more.
        if (v == "hold" && std::stoll(c.args[1]) > 1) events_.push_back({Kind::wait_ui, "", 0, false, std::stoll(c.args[1]) - 1});
        events_.push_back({Kind::key_up, "", ch.key});
    } else if (v == "drag") drag(c.args[0], std::stof(c.args[1]), std::stof(c.args[2]), false);
    else if (v == "look") drag("viewport", std::stof(c.args[0]), std::stof(c.args[1]), true);
    else if (v == "load") {
        type_into("file.path", c.args[0]);
        click("file.load");
    } else if (v == "save_hold") {
        events_.push_back({Kind::arm_save_hold});
        type_into("file.path", c.args[0]);
        click("file.save");
    } else if (v == "expect_widget") events_.push_back({Kind::expect_widget, c.args[0]});
    else if (v == "expect_no_widget") events_.push_back({Kind::expect_no_widget, c.args[0]});
    else if (v == "dump_state") events_.push_back({Kind::dump_state, c.args[0]});
    else if (v == "dump_frame") events_.push_back({Kind::dump_frame, c.args[0]});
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
        case Kind::move_by:
            mouse_x += e.dx;
            mouse_y += e.dy;
            break;
        case Kind::down: mouse_down_ = true; break;
        case Kind::up: mouse_down_ = false; break;
        case Kind::right_down: mouse_right_ = true; break;
        case Kind::right_up: mouse_right_ = false; break;
        case Kind::key_down:
            keys_down_.push_back(e.key);
            ctrl_ = e.ctrl;
            shift_ = e.shift;
            alt_ = e.alt;
            break;
        case Kind::key_up:
            keys_down_.erase(std::remove(keys_down_.begin(), keys_down_.end(), e.key), keys_down_.end());
            ctrl_ = shift_ = alt_ = false;
            break;
        case Kind::wait_ui: done = --e.count <= 0; break;
        case Kind::expect_widget:
            if (!widgets().find(e.text)) {
                if (++e.count <= k_find_frames) {
                    done = false;
                    break;
                }
                return rt::Error{rt::str("script line ", line_, ": expected widget '", e.text, "' on screen")};
            }
            break;
        case Kind::expect_no_widget:
            if (widgets().find(e.text)) return rt::Error{rt::str("script line ", line_, ": widget '", e.text, "' is on screen")};
            break;
        case Kind::dump_state: GL_TRY(dump_state(st, e.text)); break;
        case Kind::dump_frame: GL_TRY(dump_frame(st, e.text)); break;
        case Kind::arm_save_hold: st.hold_next_save = true; break;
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
    io.MouseDown[1] = mouse_right_;
    io.DeltaTime = 1.0f / 30.0f;   // fixed UI frame time: timed input (flying) is reproducible
    for (bool& k : io.KeysDown) k = false;
    for (int k : keys_down_)
        if (k >= 0 && k < int(IM_ARRAYSIZE(io.KeysDown))) io.KeysDown[k] = true;
    io.KeyCtrl = ctrl_;
    io.KeyShift = shift_;
    io.KeyAlt = alt_;
    io.KeySuper = false;
    for (char c : pending_chars_) io.AddInputCharacter(static_cast<unsigned char>(c));
}

std::string ScriptPlayer::take_screenshot_request() {
    std::string s;
    s.swap(screenshot_);
    return s;
}

}  // namespace editor
