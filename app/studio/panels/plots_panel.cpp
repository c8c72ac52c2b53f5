#include "app/studio/panels/plots_panel.h"

#include <cfloat>
#include <cstdio>
#include <vector>

#include "app/studio/panels/panel_window.h"

namespace avt {

namespace {

// One series as a line plot, its latest value written over it; min/max FLT_MAX = automatic.
void plot(const char* label, const char* unit, const std::vector<float>& values, float height, float min = FLT_MAX,
          float max = FLT_MAX) {
  char overlay[64];
  if (values.empty())
    std::snprintf(overlay, sizeof overlay, "%s: -", label);
  else
    std::snprintf(overlay, sizeof overlay, "%s: %.2f %s", label, values.back(), unit);
  ImGui::PlotLines((std::string("##") + label).c_str(), values.data(), static_cast<int>(values.size()), 0, overlay,
                   min, max, ImVec2(ImGui::GetContentRegionAvail().x, height));
}

}  // namespace

void draw_plots_panel(const PanelContext& ctx, const PanelRect& rect) {
  PanelWindow window("Plots", rect, ImGuiWindowFlags_NoScrollbar);
  if (!window.visible()) return;
  const EpisodeSeries& s = ctx.snapshot.series;
  const float height = (ImGui::GetContentRegionAvail().y - 4 * ImGui::GetStyle().ItemSpacing.y) / 5;
  plot("reward", "", s.reward, height);
  plot("error e", "m", s.error_m, height, 0);
  plot("distance", "m", s.distance_m, height, 0);
  plot("in view", "", s.in_view, height, -0.1f, 1.1f);
  plot("delta-v", "m/s", s.delta_v_mps, height, 0);
}

}  // namespace avt
