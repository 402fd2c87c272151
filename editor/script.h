// `--script FILE`: UI actions replayed through injected input. Each command becomes a sequence of input
// events (mouse moves, button presses, keys, typed characters) that the player feeds to Dear ImGui's IO one
// UI frame at a time, in place of the window's own input, so a script drives the same widgets as a user.
// Widgets are found by the ids the panels record (widgets.h).
//
// Commands, one per line ('#' starts a comment; arguments with spaces in double quotes):
//   click ID                 move the mouse to widget ID and click it
//   select NAME              click entity NAME in the entity list (= click entity:NAME)
//   set ID VALUE             click text field ID, select all, type VALUE, press Enter
//   stage NAME               show stage NAME (= click stage.NAME)
//   save PATH                type PATH into the file field and click Save
//   wait_idle                wait until the frame is rendered and the progressive refinement is done
//   frames N                 render N more frames (even when the refinement is done) and wait for them
//   screenshot PATH          write the window as a PNG
//   expect_status TEXT       fail unless the status line contains TEXT (e.g. after save)
//   key KEYS                 press and release a key chord: "ctrl+z", "ctrl+shift+z", "f1", "w"
//   hold KEYS N              hold a key chord down for N UI frames (fly: "w", "shift+w"), then release it
//   drag ID DX DY            left mouse: press on widget ID ("light:ceiling-light"), move by (DX, DY) px, release
//   look DX DY               right mouse: press in the viewport's centre, move by (DX, DY) px, release
//   load PATH                type PATH into the file field and click Load
//   expect_widget ID         fail unless widget ID is on screen (e.g. help.shortcuts after F1)
//   expect_no_widget ID      fail if widget ID is on screen
//   dump_state PATH          write the ECS state (state_dump.h) and the editor's (selection, history, viewport,
//                            camera) as JSON: what the tests compare
//   dump_frame PREFIX        write the last frame: PREFIX.exr (linear) and PREFIX.png (the GPU's display image)
//   save_hold PATH           test hook: like save, but the save stops after writing its temporary file, writes
//                            "PATH.held" (pid, temporary file) and waits to be killed (kill-during-save test)
//   quit                     end the editor (exit code 0 unless something failed)
//
// Script mode runs UI frames at a fixed 1/30 s (io.DeltaTime), so timed input (fly speed) is reproducible.
#pragma once
#include <deque>
#include <string>
#include <vector>

#include "runtime/error.h"

struct ImGuiIO;

namespace editor {

struct EditorState;

struct ScriptCommand {
    int line = 0;
    std::string verb;
    std::vector<std::string> args;
};

rt::Result<std::vector<ScriptCommand>> parse_script(const std::string& text, const std::string& where);
rt::Result<std::vector<ScriptCommand>> load_script(const std::string& path);

class ScriptPlayer {
public:
    explicit ScriptPlayer(std::vector<ScriptCommand> commands) : commands_(std::move(commands)) {}

    // Called once per UI frame after the platform backend's NewFrame and before ImGui::NewFrame: advances the
    // script and writes the virtual mouse and keyboard into `io`. Errors end the run.
    rt::Status step(EditorState& state, ImGuiIO& io);

    // Set by `screenshot`: the path to write once this frame is drawn (then cleared by the caller).
    std::string take_screenshot_request();
    bool quit_requested() const { return quit_; }
    bool finished() const { return quit_ || (next_ >= commands_.size() && events_.empty()); }
    int current_line() const { return line_; }

private:
    enum class Kind {
        move, move_by, down, up, right_down, right_up, key_down, key_up, chars, wait_idle, wait_frames, wait_ui,
        screenshot, expect_status, expect_widget, expect_no_widget, dump_state, dump_frame, arm_save_hold, quit
    };
    struct Event {
        Kind kind;
        std::string text;     // widget id, characters, path
        int key = 0;          // GLFW key code
        bool ctrl = false;
        long long count = 0;  // frames to wait
        bool shift = false, alt = false;
        float dx = 0.0f, dy = 0.0f;
    };
    rt::Status expand(const ScriptCommand& c);
    void click(const std::string& id);
    void type_into(const std::string& id, const std::string& text);
    void drag(const std::string& id, float dx, float dy, bool right);
    void apply(ImGuiIO& io) const;

    std::vector<ScriptCommand> commands_;
    size_t next_ = 0;
    std::deque<Event> events_;
    int line_ = 0;
    // Virtual device state.
    float mouse_x = -1.0f, mouse_y = -1.0f;
    bool mouse_down_ = false, mouse_right_ = false;
    std::vector<int> keys_down_;
    bool ctrl_ = false, shift_ = false, alt_ = false;
    std::string pending_chars_;
    std::string screenshot_;
    bool quit_ = false;
    unsigned long long wait_target_ = 0;
    bool waiting_ = false;
};

}  // namespace editor
