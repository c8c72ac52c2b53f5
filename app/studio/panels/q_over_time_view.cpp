#include "app/studio/panels/q_over_time_view.h"

#include <algorithm>

#include "app/studio/study/qmap_images.h"

namespace avt {

namespace {

ImU32 colour_of(const cv::Vec3b& rgb) { return IM_COL32(rgb[0], rgb[1], rgb[2], 255); }

void tooltip(const QDecision& row, int action) {
  const int greedy = greedy_of(row);
  ImGui::BeginTooltip();
  ImGui::Text("step %d, action %d: Q = %.3f", row.step, action, row.q[action]);
  ImGui::Text("greedy %d, chosen %d", greedy, row.action);
  for (int a = 0; a < kActionCount; ++a) ImGui::Text("  Q%-2d %8.3f%s", a, row.q[a], a == greedy ? "  <- greedy" : "");
  ImGui::EndTooltip();
}

}  // namespace

void draw_q_over_time(const PanelContext& ctx, float height_px) {
  const std::vector<QDecision>& rows = ctx.snapshot.q_history;
  ImGui::Text("Q over time: %s", ctx.snapshot.agent_name.c_str());
  if (rows.empty()) {
    ImGui::TextDisabled("the agent reports no Q-values (a DQN does: dqn:PATH)");
    ImGui::Dummy(ImVec2(0, height_px - ImGui::GetTextLineHeightWithSpacing()));
    return;
  }
  // Columns as wide as the panel allows, at least 3 px: the newest decisions on the right.
  const float label_w = 28;
  const float width = ImGui::GetContentRegionAvail().x - label_w;
  const int shown = std::min(static_cast<int>(rows.size()), std::max(1, static_cast<int>(width / 3)));
  const float cell_w = width / shown, cell_h = height_px / kActionCount;
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  for (int a = 0; a < kActionCount; ++a)
    draw->AddText(ImVec2(origin.x, origin.y + a * cell_h + (cell_h - ImGui::GetFontSize()) / 2),
                  IM_COL32(200, 200, 200, 255), std::to_string(a).c_str());
  const std::size_t first = rows.size() - static_cast<std::size_t>(shown);
  for (int c = 0; c < shown; ++c) {
    const QDecision& row = rows[first + static_cast<std::size_t>(c)];
    const auto [lo, hi] = std::minmax_element(row.q.begin(), row.q.end());
    const double span = std::max(*hi - *lo, 1e-9);
    const int greedy = greedy_of(row);
    const float x0 = origin.x + label_w + c * cell_w;
    for (int a = 0; a < kActionCount; ++a) {
      const ImVec2 p0(x0, origin.y + a * cell_h), p1(x0 + cell_w, origin.y + (a + 1) * cell_h);
      draw->AddRectFilled(p0, p1, colour_of(viridis_rgb((row.q[a] - *lo) / span)));
      if (a == row.action) draw->AddRect(p0, p1, IM_COL32(0, 0, 0, 255), 0, 0, 2);
      if (a == greedy)
        draw->AddCircleFilled(ImVec2((p0.x + p1.x) / 2, (p0.y + p1.y) / 2), std::min(cell_w, cell_h) / 4,
                              IM_COL32(255, 255, 255, 255));
    }
  }
  ImGui::InvisibleButton("##q-over-time", ImVec2(label_w + width, height_px));
  ctx.widgets.mark("study/q-over-time");
  if (ImGui::IsItemHovered()) {
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    const int c = static_cast<int>((mouse.x - origin.x - label_w) / cell_w);
    const int a = static_cast<int>((mouse.y - origin.y) / cell_h);
    if (c >= 0 && c < shown && a >= 0 && a < kActionCount) tooltip(rows[first + static_cast<std::size_t>(c)], a);
  }
}

}  // namespace avt
