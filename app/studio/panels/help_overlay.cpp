#include "app/studio/panels/help_overlay.h"

#include "app/studio/widgets/named_widgets.h"

namespace avt {

namespace {
struct HelpLine {
  const char* keys;
  const char* meaning;
};
// The teleop lines follow agents/manual/manual_agent.h; directions are the camera's
// (x right, y down, z forward). A held key thrusts every step in force mode.
constexpr HelpLine kLines[] = {
    {"Space", "play / pause"},
    {"Right", "one step (paused)"},
    {"Backspace", "reset the episode (applies scene edits)"},
    {"F1", "this help"},
    {"F12", "screenshot of the window"},
    {"", ""},
    {"W / S", "action 5 forward (+z) / 6 back (-z)"},
    {"D / A", "action 1 right (+x) / 2 left (-x)"},
    {"F / R", "action 3 down (+y) / 4 up (-y)"},
    {"C / Z", "action 7 right-down / 8 left-down"},
    {"E / Q", "action 9 right-up / 10 left-up"},
    {"(none)", "action 0: no thrust"},
    {"", ""},
    {"left drag", "orbit the observer view"},
    {"right drag", "pan the observer view"},
    {"wheel", "zoom the observer view"},
    {"click", "select the target under the mouse"},
    {"drag the sun", "turn the sun, 0.5 deg/px (observer: sun on, a lit scene)"},
};
}  // namespace

void draw_help_overlay(const PanelContext& ctx) {
  if (!ctx.model.view().help) return;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x / 2, display.y / 2), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.92f);
  const int flags = ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
                    ImGuiWindowFlags_NoSavedSettings;
  if (ImGui::Begin("Help (F1)", nullptr, flags)) {
    ImGui::TextUnformatted("Teleoperation works while the manual agent flies.");
    ImGui::Separator();
    for (const HelpLine& line : kLines) {
      if (!*line.keys) {
        ImGui::Spacing();
        continue;
      }
      ImGui::TextColored(ImVec4(1, 0.85f, 0.4f, 1), "%-11s", line.keys);
      ImGui::SameLine(110);
      ImGui::TextUnformatted(line.meaning);
    }
    if (named_button(ctx.widgets, "help/close", "Close")) ctx.emit(ui::ToggleHelp{});
  }
  ImGui::End();
}

}  // namespace avt
