// Widgets the script player can find: each wrapper draws a Dear ImGui widget and records its screen
// rectangle under a stable id ("transform.position.x", "entity:ceiling-light", "settings.gi.lgh"), so that a
// script drives the UI exactly as a user does, by moving the mouse there, clicking and typing.
#pragma once
#include <map>
#include <string>

#include <imgui.h>

namespace editor {

struct WidgetRect {
    ImVec2 min, max;
    ImVec2 centre() const { return ImVec2((min.x + max.x) * 0.5f, (min.y + max.y) * 0.5f); }
};

// The rectangles of the frame that was drawn last (a script step reads them before the next frame).
class WidgetMap {
public:
    void begin_frame() { current_.clear(); }
    void end_frame() { last_ = current_; }
    // Records the rectangle of the item ImGui drew last.
    void record(const std::string& id);
    // Records an explicit rectangle (things that are not ImGui items: light markers, the viewport).
    void record_rect(const std::string& id, ImVec2 min, ImVec2 max) { current_[id] = WidgetRect{min, max}; }
    const WidgetRect* find(const std::string& id) const;
    const std::map<std::string, WidgetRect>& last() const { return last_; }

private:
    std::map<std::string, WidgetRect> current_, last_;
};

WidgetMap& widgets();

namespace ui {

// Text field for a float, committed by Enter (or by leaving the field after an edit). True when committed.
bool input_float(const std::string& id, const char* label, float& value, const char* format = "%.4g");
bool input_int(const std::string& id, const char* label, int& value);
bool input_text(const std::string& id, const char* label, std::string& value);
bool button(const std::string& id, const char* label);
bool radio(const std::string& id, const char* label, bool active);
bool selectable(const std::string& id, const char* label, bool selected);
bool checkbox(const std::string& id, const char* label, bool& value);

}  // namespace ui

}  // namespace editor
