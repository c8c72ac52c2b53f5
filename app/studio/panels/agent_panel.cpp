#include "app/studio/panels/agent_panel.h"

#include <imgui_stdlib.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "app/studio/panels/panel_window.h"
#include "app/studio/widgets/flow_layout.h"
#include "app/studio/widgets/named_widgets.h"

namespace avt {

namespace {

void draw_vector(const char* label, const Eigen::Vector3d& v, const char* unit) {
  ImGui::Text("%-9s % 7.2f % 7.2f % 7.2f %s", label, v.x(), v.y(), v.z(), unit);
}

// Q-values of the last decision as bars, the greedy action named.
void draw_q_values(const std::vector<double>& q) {
  std::vector<float> values(q.begin(), q.end());
  const auto best = std::max_element(values.begin(), values.end());
  char overlay[48];
  std::snprintf(overlay, sizeof overlay, "greedy action %d (Q %.2f)", static_cast<int>(best - values.begin()), *best);
  ImGui::PlotHistogram("##q", values.data(), static_cast<int>(values.size()), 0, overlay, FLT_MAX, FLT_MAX,
                       ImVec2(ImGui::GetContentRegionAvail().x, 70));
  ImGui::TextDisabled("actions 0..10 left to right");
}

void draw_telemetry(const SimSnapshot& s) {
  const AgentTelemetry& t = s.telemetry;
  if (!t.q_values.empty()) draw_q_values(t.q_values);
  if (t.box.area() > 0)
    ImGui::Text("box      x %.0f y %.0f  %.0f x %.0f px  tracker %s", t.box.x, t.box.y, t.box.width, t.box.height,
                t.tracker_ok ? "ok" : "lost");
  if (t.has_estimate) {
    draw_vector("estimate", t.p_C_T_estimate, "m (p_C_T)");
    draw_vector("truth", s.info.p_C_T_m, "m");
  }
  if (!t.pid_p.isZero() || !t.pid_i.isZero() || !t.pid_d.isZero()) {
    draw_vector("PID P", t.pid_p, "");
    draw_vector("PID I", t.pid_i, "");
    draw_vector("PID D", t.pid_d, "");
  }
  if (t.q_values.empty() && t.box.area() == 0 && !t.has_estimate) ImGui::TextDisabled("no telemetry from this agent");
}

}  // namespace

// The shipped DRLAVT (an ensemble file naming two checkpoints) is what a newcomer wants first,
// when the studio runs from the repository root.
constexpr const char* kShippedModel = "assets/models/convnet_rgbd_ensemble.json";

AgentPanel::AgentPanel(const std::string& registry_help) : choices_(agent_choices(registry_help)) {
  if (std::filesystem::exists(kShippedModel)) arguments_["dqn:"] = kShippedModel;
}

void AgentPanel::draw_switcher(const PanelContext& ctx) {
  const std::string& current = ctx.snapshot.agent_spec;
  bool first = true;
  for (const AgentChoice& choice : choices_) {
    if (!choice.argument.empty()) continue;
    // As many to a row as fit.
    if (!first) flow_next(toggle_width(choice.spec.c_str()));
    first = false;
    if (named_radio(ctx.widgets, "agent/" + choice.spec, choice.spec.c_str(), current == choice.spec) &&
        current != choice.spec)
      ctx.emit(ui::SwitchAgent{choice.spec});
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", choice.label.c_str());
  }
  // Specs that take an argument (a checkpoint, a script): a path field and a button.
  for (const AgentChoice& choice : choices_) {
    if (choice.argument.empty()) continue;
    // "dqn:" -> widgets "agent/dqn" (button) and "agent/dqn-argument" (path field).
    const std::string kind = choice.spec.substr(0, choice.spec.size() - 1);
    std::string& argument = arguments_[choice.spec];
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 110);
    ImGui::InputTextWithHint(("##" + kind).c_str(), choice.argument.c_str(), &argument);
    ctx.widgets.mark("agent/" + kind + "-argument");
    ImGui::SameLine();
    if (named_button(ctx.widgets, "agent/" + kind, ("use " + kind).c_str(), ImVec2(100, 0)) && !argument.empty())
      ctx.emit(ui::SwitchAgent{choice.spec + argument});
  }
}

void AgentPanel::draw(const PanelContext& ctx, const PanelRect& rect) {
  PanelWindow window("Agent", rect);
  if (!window.visible()) return;
  draw_switcher(ctx);
  ImGui::Separator();
  const SimSnapshot& s = ctx.snapshot;
  ImGui::Text("running: %s   action %d", s.agent_name.c_str(), s.action);
  draw_telemetry(s);
}

}  // namespace avt
