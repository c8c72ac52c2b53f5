#include "app/studio/panels/status_bar.h"

#include "app/studio/panels/panel_window.h"

namespace avt {

void draw_status_bar(const PanelContext& ctx, const PanelRect& rect) {
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8, 5));
  PanelWindow window("##status", rect, ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
  ImGui::PopStyleVar();
  if (!window.visible()) return;
  const SimSnapshot& s = ctx.snapshot;
  ImGui::Text("%s | step %d | t %.1f s | %.0f steps/s | return %.1f | delta-v %.2f m/s  propellant %.3f kg | "
              "episodes %d  AEL %.1f  AER %.1f | UI %.0f fps",
              s.playing ? "playing" : "paused", s.step, s.time_s, s.steps_per_s, s.episode_return, s.info.delta_v_mps,
              s.propellant_kg, s.episodes, s.ael, s.aer, ctx.ui_fps);
  // The latest message: the model's own (UI actions) or the simulation's.
  const UiModel& m = ctx.model;
  if (!m.message().empty()) {
    ImGui::SameLine();
    const ImVec4 colour = m.message_is_error() ? ImVec4(1.0f, 0.4f, 0.35f, 1) : ImVec4(0.6f, 0.85f, 0.6f, 1);
    ImGui::TextColored(colour, "| %s", m.message().c_str());
  }
}

}  // namespace avt
