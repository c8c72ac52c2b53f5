#include "app/studio/widgets/widget_registry.h"

#include <imgui.h>

namespace avt {

void WidgetRegistry::end_frame() {
  previous_.swap(current_);
  current_.clear();
}

void WidgetRegistry::mark(const std::string& name) {
  if (!ImGui::IsItemVisible()) return;
  const ImVec2 lo = ImGui::GetItemRectMin();
  const ImVec2 hi = ImGui::GetItemRectMax();
  current_[name] = WidgetRect{lo.x, lo.y, hi.x - lo.x, hi.y - lo.y};
}

std::optional<WidgetRect> WidgetRegistry::find(const std::string& name) const {
  const auto found = previous_.find(name);
  if (found == previous_.end()) return std::nullopt;
  return found->second;
}

std::string WidgetRegistry::names() const {
  std::string list;
  for (const auto& [name, rect] : previous_) list += (list.empty() ? "" : ", ") + name;
  return list;
}

}  // namespace avt
