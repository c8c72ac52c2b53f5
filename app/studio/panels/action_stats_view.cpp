#include "app/studio/panels/action_stats_view.h"

#include <array>
#include <cstdio>

#include "app/studio/widgets/named_widgets.h"

namespace avt {

namespace {

// Shares of the 11 actions as a bar chart, with the decisions of each phase under it.
void histogram(const char* id, const ActionStatistics& stats, float width_px) {
  std::array<float, kActionCount> shares{};
  int most = 0;
  for (int a = 0; a < kActionCount; ++a) {
    shares[a] = static_cast<float>(stats.share(a));
    if (shares[a] > shares[most]) most = a;
  }
  char overlay[64];
  std::snprintf(overlay, sizeof overlay, "%ld decisions, most: %d (%.0f %%)", stats.steps(), most, 100 * shares[most]);
  ImGui::PlotHistogram(id, shares.data(), kActionCount, 0, overlay, 0.0f, 1.0f, ImVec2(width_px, 70));
  if (ImGui::IsItemHovered()) {
    ImGui::BeginTooltip();
    for (int a = 0; a < kActionCount; ++a)
      ImGui::Text("action %-2d %5ld  %5.1f %%", a, stats.action_steps(a), 100 * shares[a]);
    ImGui::EndTooltip();
  }
  ImGui::TextDisabled("approach %ld, tracking %ld, lost %ld", stats.phase_steps(EpisodePhase::Approach),
                      stats.phase_steps(EpisodePhase::Tracking), stats.phase_steps(EpisodePhase::Lost));
}

}  // namespace

void draw_action_stats_view(const PanelContext& ctx, ActionStatsControls& c, float width_px) {
  const SimSnapshot& s = ctx.snapshot;
  ImGui::TextUnformatted("Actions this episode");
  histogram("##actions-episode", s.episode_actions, width_px);
  ctx.widgets.mark("study/actions-episode");
  // Since the studio started: one histogram per agent that flew, chosen here.
  const std::string& shown = c.agent_spec.empty() ? s.agent_spec : c.agent_spec;
  ImGui::TextUnformatted("Since the studio started:");
  for (const auto& [spec, stats] : s.session_actions) {
    ImGui::SameLine();
    if (named_radio(ctx.widgets, "study/actions-agent/" + spec, spec.c_str(), spec == shown)) c.agent_spec = spec;
  }
  const auto session = s.session_actions.find(shown);
  if (session != s.session_actions.end()) histogram("##actions-session", session->second, width_px);
  ctx.widgets.mark("study/actions-session");
}

}  // namespace avt
