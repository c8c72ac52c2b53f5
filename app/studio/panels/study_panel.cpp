#include "app/studio/panels/study_panel.h"

#include <cstdio>

#include "app/studio/panels/panel_window.h"
#include "app/studio/panels/q_over_time_view.h"
#include "app/studio/widgets/named_widgets.h"

namespace avt {

namespace {
constexpr float kQOverTimeHeightPx = 150;  // px, eleven rows of the Q heatmap
constexpr float kMapColumnShare = 0.56f;   // of the panel's width, for the twelve Q maps
}  // namespace

void StudyPanel::draw(const PanelContext& ctx, const PanelRect& rect) {
  PanelWindow window("Study", rect);
  if (!window.visible()) return;
  if (named_button(ctx.widgets, "study/close", "Back to the observer")) ctx.emit(ui::ToggleStudy{});
  ImGui::SameLine();
  draw_progress(ctx);
  draw_q_over_time(ctx, kQOverTimeHeightPx);
  ImGui::Separator();
  // Two columns: the maps on the left; statistics, motion and dump on the right.
  const float width = ImGui::GetContentRegionAvail().x;
  const float map_w = width * kMapColumnShare;
  ImGui::BeginChild("##study-maps", ImVec2(map_w, 0));
  draw_qmap_view(ctx, qmap_);
  ImGui::EndChild();
  ImGui::SameLine();
  ImGui::BeginChild("##study-stats", ImVec2(0, 0));
  const float column_w = ImGui::GetContentRegionAvail().x;
  draw_action_stats_view(ctx, actions_, column_w);
  ImGui::Separator();
  draw_motion_study_view(ctx, motion_, column_w);
  ImGui::Separator();
  draw_dump(ctx);
  ImGui::EndChild();
}

void StudyPanel::draw_progress(const PanelContext& ctx) {
  const StudyProgressView& p = ctx.study.progress;
  if (!p.busy) {
    ImGui::TextDisabled("no study running");
    return;
  }
  // Rate and time left, as every long job in AVT Studio prints them.
  char text[128];
  std::snprintf(text, sizeof text, "%s: %d/%d, %.1f s, %.0f s left", p.what.c_str(), p.done, p.total, p.elapsed_s,
                p.left_s);
  ImGui::ProgressBar(p.total > 0 ? static_cast<float>(p.done) / p.total : 0.0f, ImVec2(260, 0), text);
  ctx.widgets.mark("study/progress");
  ImGui::SameLine();
  if (named_button(ctx.widgets, "study/cancel", "Cancel")) ctx.emit(ui::CancelStudy{});
}

void StudyPanel::draw_dump(const PanelContext& ctx) {
  ImGui::TextUnformatted("Dump (the files avt study writes)");
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 70);
  ImGui::InputTextWithHint("##dump-folder", ctx.model.output_dir().string().c_str(), dump_folder_, sizeof dump_folder_);
  ctx.widgets.mark("study/dump-folder");
  ImGui::SameLine();
  if (named_button(ctx.widgets, "study/dump", "Dump")) ctx.emit(ui::DumpStudy{dump_folder_});
}

}  // namespace avt
