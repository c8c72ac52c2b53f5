#include "app/studio/panels/motion_study_view.h"

#include <cstdio>
#include <string>

#include "app/studio/widgets/named_widgets.h"

namespace avt {

namespace {

// One pattern's counts summed over the study's targets, and its agreement.
void pattern_histogram(const MotionStudyResult& r, MotionPreset pattern, float width_px) {
  std::array<float, kActionCount> counts{};
  double agree = 0, chance = 0;
  int steps = 0;
  for (const MotionCell& c : r.cells)
    if (c.pattern == pattern) {
      for (int a = 0; a < kActionCount; ++a) counts[a] += static_cast<float>(c.counts[a]);
      agree += c.agreement * c.steps;
      chance += c.chance * c.steps;
      steps += c.steps;
    }
  char overlay[80];
  std::snprintf(overlay, sizeof overlay, "%s: agreement %.2f (chance %.2f)", to_string(pattern),
                steps ? agree / steps : 0.0, steps ? chance / steps : 0.0);
  ImGui::PlotHistogram((std::string("##motion-") + to_string(pattern)).c_str(), counts.data(), kActionCount, 0, overlay,
                       0.0f, 3.4e38f, ImVec2(width_px, 46));
}

}  // namespace

void draw_motion_study_view(const PanelContext& ctx, MotionStudyControls& c, float width_px) {
  const StudyResults& study = ctx.study;
  ImGui::TextUnformatted("Motion patterns (Fig. 16), chaser held still");
  for (std::size_t i = 0; i < c.patterns.size(); ++i) {
    if (i % 3 != 0) ImGui::SameLine();
    const char* name = to_string(motion_patterns()[i]);
    named_checkbox(ctx.widgets, std::string("study/pattern/") + name, name, &c.patterns[i]);
  }
  if (named_radio(ctx.widgets, "study/motion-current", "current target", !c.held_out)) c.held_out = false;
  ImGui::SameLine();
  if (named_radio(ctx.widgets, "study/motion-held-out", "held-out set", c.held_out)) c.held_out = true;
  ImGui::SetNextItemWidth(80);
  ImGui::DragInt("steps", &c.steps, 1, 1, 1000);
  ctx.widgets.mark("study/motion-steps");
  ImGui::SameLine();
  ImGui::BeginDisabled(study.progress.busy);
  if (named_button(ctx.widgets, "study/motion-run", "Run")) {
    ui::RunMotionStudy run;
    for (std::size_t i = 0; i < c.patterns.size(); ++i)
      if (c.patterns[i]) run.patterns.push_back(motion_patterns()[i]);
    run.held_out = c.held_out;
    run.steps = c.steps;
    if (!run.patterns.empty()) ctx.emit(run);
  }
  ImGui::EndDisabled();
  if (!study.motion) {
    ImGui::TextDisabled("no study yet");
    return;
  }
  const MotionStudyResult& r = *study.motion;
  ImGui::Text("%s: agreement %.3f, chance %.3f, %zu target(s)", r.agent_name.c_str(), r.agreement, r.chance,
              r.targets.size());
  for (MotionPreset pattern : r.patterns) pattern_histogram(r, pattern, width_px);
  ctx.widgets.mark("study/motion-result");
}

}  // namespace avt
