#include "app/studio/panels/controls_panel.h"

#include <cstdio>

#include "app/studio/panels/panel_window.h"
#include "app/studio/widgets/flow_layout.h"
#include "app/studio/widgets/named_widgets.h"

namespace avt {

namespace {
constexpr double kSpeeds[] = {0.25, 0.5, 1, 2, 4, 8};  // unitless real-time factors offered
}

void draw_controls_panel(const PanelContext& ctx, const PanelRect& rect) {
  PanelWindow window("Simulation", rect);
  if (!window.visible()) return;
  const UiModel& m = ctx.model;

  // Play state and episode buttons.
  if (named_button(ctx.widgets, "controls/play", m.playing() ? "Pause" : "Play", ImVec2(70, 0)))
    ctx.emit(ui::TogglePlay{});
  ImGui::SameLine();
  ImGui::BeginDisabled(m.playing());
  if (named_button(ctx.widgets, "controls/step", "Step", ImVec2(60, 0))) ctx.emit(ui::StepOnce{});
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (named_button(ctx.widgets, "controls/reset", m.draft_pending() ? "Reset (apply edits)" : "Reset"))
    ctx.emit(ui::ResetEpisode{});
  ImGui::SameLine();
  if (named_button(ctx.widgets, "controls/study", m.view().study ? "Observer" : "Study")) ctx.emit(ui::ToggleStudy{});

  // Speed: real-time factors, or as fast as the machine goes.
  ImGui::TextUnformatted("Speed");
  for (double speed : kSpeeds) {
    char label[16], name[32];
    std::snprintf(label, sizeof label, "x%g", speed);
    std::snprintf(name, sizeof name, "controls/speed-%g", speed);
    flow_next(toggle_width(label));
    if (named_radio(ctx.widgets, name, label, !m.as_fast_as_possible() && m.speed() == speed))
      ctx.emit(ui::SetSpeed{speed, false});
  }
  flow_next(toggle_width("max"));
  if (named_radio(ctx.widgets, "controls/speed-max", "max", m.as_fast_as_possible()))
    ctx.emit(ui::SetSpeed{m.speed(), true});

  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("Space play/pause   Right step   Backspace reset   F1 help   F2 study");
  ImGui::PopStyleColor();
}

}  // namespace avt
