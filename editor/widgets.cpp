#include "editor/widgets.h"

#include <algorithm>
#include <cstring>
#include <vector>

namespace editor {

void WidgetMap::record(const std::string& id) {
    current_[id] = WidgetRect{ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
}

const WidgetRect* WidgetMap::find(const std::string& id) const {
    auto it = last_.find(id);
    return it == last_.end() ? nullptr : &it->second;
}

WidgetMap& widgets() {
    static WidgetMap map;
    return map;
}

namespace ui {

namespace {

// Enter commits; so does leaving the field after typing (a user clicking elsewhere keeps the edit).
bool committed(bool enter) { return enter || ImGui::IsItemDeactivatedAfterEdit(); }

// A text field's item rectangle includes its label, which does not take clicks: record the field alone
// (`width` = ImGui::CalcItemWidth() before the widget).
void record_field(const std::string& id, float width) {
    const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
    widgets().record_rect(id, min, ImVec2(std::min(max.x, min.x + width), max.y));
}

}  // namespace

bool input_float(const std::string& id, const char* label, float& value, const char* format) {
    ImGui::PushID(id.c_str());
    const float width = ImGui::CalcItemWidth();
    const bool enter = ImGui::InputFloat(label, &value, 0.0f, 0.0f, format, ImGuiInputTextFlags_EnterReturnsTrue);
    record_field(id, width);
    const bool done = committed(enter);
    ImGui::PopID();
    return done;
}

bool input_int(const std::string& id, const char* label, int& value) {
    ImGui::PushID(id.c_str());
    const float width = ImGui::CalcItemWidth();
    const bool enter = ImGui::InputInt(label, &value, 0, 0, ImGuiInputTextFlags_EnterReturnsTrue);
    record_field(id, width);
    const bool done = committed(enter);
    ImGui::PopID();
    return done;
}

bool input_text(const std::string& id, const char* label, std::string& value) {
    ImGui::PushID(id.c_str());
    std::vector<char> buf(1024, '\0');
    std::strncpy(buf.data(), value.c_str(), buf.size() - 1);
    const float width = ImGui::CalcItemWidth();
    const bool enter = ImGui::InputText(label, buf.data(), buf.size(), ImGuiInputTextFlags_EnterReturnsTrue);
    record_field(id, width);
    // The text is kept while typing (the buffer is rebuilt every frame), so copy it back every frame.
    value = buf.data();
    const bool done = committed(enter);
    ImGui::PopID();
    return done;
}

bool button(const std::string& id, const char* label) {
    ImGui::PushID(id.c_str());
    const bool pressed = ImGui::Button(label);
    widgets().record(id);
    ImGui::PopID();
    return pressed;
}

bool radio(const std::string& id, const char* label, bool active) {
    ImGui::PushID(id.c_str());
    const bool pressed = ImGui::RadioButton(label, active);
    widgets().record(id);
    ImGui::PopID();
    return pressed;
}

bool selectable(const std::string& id, const char* label, bool selected) {
    ImGui::PushID(id.c_str());
    const bool pressed = ImGui::Selectable(label, selected);
    widgets().record(id);
    ImGui::PopID();
    return pressed;
}

bool checkbox(const std::string& id, const char* label, bool& value) {
    ImGui::PushID(id.c_str());
    const bool pressed = ImGui::Checkbox(label, &value);
    widgets().record(id);
    ImGui::PopID();
    return pressed;
}

}  // namespace ui

}  // namespace editor
