#pragma once
// ImGui widgets that also record themselves in the WidgetRegistry under a script name.
#include <imgui.h>

#include <string>

#include "app/studio/widgets/widget_registry.h"

namespace avt {

// A button labelled `label`, clickable by scripts as `name`. True when clicked.
bool named_button(WidgetRegistry& widgets, const std::string& name, const char* label, ImVec2 size = ImVec2(0, 0));
// A checkbox; true when toggled (value updated).
bool named_checkbox(WidgetRegistry& widgets, const std::string& name, const char* label, bool* value);
// A radio button; true when clicked.
bool named_radio(WidgetRegistry& widgets, const std::string& name, const char* label, bool active);

}  // namespace avt
