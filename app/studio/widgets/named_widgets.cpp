#include "app/studio/widgets/named_widgets.h"

namespace avt {

// The script name doubles as ImGui's ID (after "##"), so labels may repeat across panels.
namespace {
std::string id_of(const char* label, const std::string& name) { return std::string(label) + "##" + name; }
}  // namespace

bool named_button(WidgetRegistry& widgets, const std::string& name, const char* label, ImVec2 size) {
  const bool clicked = ImGui::Button(id_of(label, name).c_str(), size);
  widgets.mark(name);
  return clicked;
}

bool named_checkbox(WidgetRegistry& widgets, const std::string& name, const char* label, bool* value) {
  const bool toggled = ImGui::Checkbox(id_of(label, name).c_str(), value);
  widgets.mark(name);
  return toggled;
}

bool named_radio(WidgetRegistry& widgets, const std::string& name, const char* label, bool active) {
  const bool clicked = ImGui::RadioButton(id_of(label, name).c_str(), active);
  widgets.mark(name);
  return clicked;
}

}  // namespace avt
