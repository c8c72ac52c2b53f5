#include "app/studio/widgets/flow_layout.h"

#include <imgui.h>

namespace avt {

void flow_next(float next_width_px) {
  ImGui::SameLine();
  if (ImGui::GetContentRegionAvail().x < next_width_px) ImGui::NewLine();
}

float toggle_width(const char* label) {
  const ImGuiStyle& style = ImGui::GetStyle();
  return ImGui::GetFrameHeight() + style.ItemInnerSpacing.x + ImGui::CalcTextSize(label, nullptr, true).x;
}

}  // namespace avt
