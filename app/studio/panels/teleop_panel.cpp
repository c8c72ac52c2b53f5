#include "app/studio/panels/teleop_panel.h"

#include <string>

#include "app/studio/panels/panel_window.h"
#include "app/studio/widgets/named_widgets.h"

namespace avt {

namespace {

struct ActionButton {
  int action;         // 0..10
  const char* label;  // with its key
};

// Rows as on the keyboard: image-left/up corner first (x right, y down, z forward).
constexpr ActionButton kRows[3][3] = {
    {{10, "Q\nup-left"}, {4, "R\nup"}, {9, "E\nup-right"}},
    {{2, "A\nleft"}, {0, "-\nhold"}, {1, "D\nright"}},
    {{8, "Z\ndown-left"}, {3, "F\ndown"}, {7, "C\ndown-right"}},
};
constexpr ActionButton kDepth[2] = {{5, "W forward"}, {6, "S back"}};

}  // namespace

void TeleopPanel::draw(const PanelContext& ctx, const PanelRect& rect) {
  PanelWindow window("Teleop", rect, ImGuiWindowFlags_NoScrollbar);
  if (!window.visible()) return;
  const bool manual = ctx.snapshot.agent_spec == "manual";
  if (!manual) ImGui::TextDisabled("switch to manual to fly");
  ImGui::BeginDisabled(!manual);
  // Each button holds its action while pressed; the one held now is reported on change.
  int held = 0;
  const float w = (ImGui::GetContentRegionAvail().x - 2 * ImGui::GetStyle().ItemSpacing.x) / 3;
  const auto button = [&](const ActionButton& b, ImVec2 size) {
    named_button(ctx.widgets, "teleop/action-" + std::to_string(b.action), b.label, size);
    if (ImGui::IsItemActive() && b.action != 0) held = b.action;
  };
  for (const auto& row : kRows) {
    for (int c = 0; c < 3; ++c) {
      if (c) ImGui::SameLine();
      button(row[c], ImVec2(w, 34));
    }
  }
  const float half = (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x) / 2;
  button(kDepth[0], ImVec2(half, 26));
  ImGui::SameLine();
  button(kDepth[1], ImVec2(half, 26));
  ImGui::EndDisabled();
  if (held != held_action_) {
    held_action_ = held;
    ctx.emit(ui::TeleopButton{held});
  }
  ImGui::Text("action %d", ctx.snapshot.action);
}

}  // namespace avt
