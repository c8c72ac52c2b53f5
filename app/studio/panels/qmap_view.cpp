#include "app/studio/panels/qmap_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/studio/study/qmap_images.h"
#include "app/studio/widgets/named_widgets.h"

namespace avt {

namespace {

constexpr int kImageColumns = 4;  // the twelve maps in three rows of four

void cell_tooltip(const SpatialQmapCell& cell) {
  ImGui::BeginTooltip();
  ImGui::Text("target at (%.2f, %.2f, %.2f) m in C, greedy %d", cell.p_C_T_m.x(), cell.p_C_T_m.y(), cell.p_C_T_m.z(),
              cell.greedy);
  for (int a = 0; a < kActionCount; ++a) ImGui::Text("  Q%-2d %8.3f", a, cell.q[a]);
  ImGui::TextDisabled("click: move the target here");
  ImGui::EndTooltip();
}

// One map image; hover and click address its cells.
void draw_map(const PanelContext& ctx, const SpatialQmap& map, const TextureView& texture, int index, float size_px) {
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float scale = size_px / std::max(map.columns, map.rows);
  const ImVec2 extent(map.columns * scale, map.rows * scale);
  ImGui::Image(texture.id, extent);
  ctx.widgets.mark("study/qmap-image-" + std::to_string(index));
  if (!ImGui::IsItemHovered()) return;
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  const int c = std::clamp(static_cast<int>((mouse.x - origin.x) / scale), 0, map.columns - 1);
  const int r = std::clamp(static_cast<int>((mouse.y - origin.y) / scale), 0, map.rows - 1);
  cell_tooltip(map.at(c, r));
  if (ImGui::IsItemClicked()) {
    // Where the cell was set, at the map's own level.
    const bool xy = map.request.plane == QmapPlane::XY;
    const Eigen::Vector3d p(map.column_m[c], xy ? map.row_m[r] : map.request.level_m, xy ? map.request.level_m : map.row_m[r]);
    ctx.emit(ui::PlaceTarget{p});
  }
}

}  // namespace

ui::SweepQmap sweep_request(const SimSnapshot& s, const QmapControls& c) {
  ui::SweepQmap sweep;
  sweep.request.plane = c.plane_xz ? QmapPlane::XZ : QmapPlane::XY;
  // The plane through the target, to the centimetre: one a CLI sweep can name (--depths 5.12).
  sweep.request.level_m = std::round((c.plane_xz ? s.info.p_C_T_m.y() : s.info.p_C_T_m.z()) * 100) / 100;
  sweep.request.half_width_m = c.half_width_m;
  sweep.request.grid_step_m = c.grid_step_m;
  sweep.q_C_T = s.info.q_C_T;
  sweep.seed = s.seed;
  return sweep;
}

void draw_qmap_view(const PanelContext& ctx, QmapControls& c) {
  const StudyResults& study = ctx.study;
  ImGui::TextUnformatted("Spatial Q map of this moment");
  if (named_radio(ctx.widgets, "study/plane-xy", "x-y at the depth", !c.plane_xz)) c.plane_xz = false;
  ImGui::SameLine();
  if (named_radio(ctx.widgets, "study/plane-xz", "x-z at the height", c.plane_xz)) c.plane_xz = true;
  ImGui::SetNextItemWidth(90);
  ImGui::DragFloat("half width (m)", &c.half_width_m, 0.05f, 0.25f, 10.0f, "%.2f");
  ctx.widgets.mark("study/half-width");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90);
  ImGui::DragFloat("step (m)", &c.grid_step_m, 0.01f, 0.05f, 5.0f, "%.2f");
  ctx.widgets.mark("study/grid-step");
  ImGui::BeginDisabled(study.progress.busy);
  if (named_button(ctx.widgets, "study/qmap-sweep", "Sweep")) ctx.emit(sweep_request(ctx.snapshot, c));
  ImGui::EndDisabled();
  if (!study.qmap || ctx.textures.qmap.size() != static_cast<std::size_t>(kQmapImages)) {
    ImGui::TextDisabled("no map yet: Sweep computes one in the background");
    return;
  }
  const SpatialQmap& map = *study.qmap;
  ImGui::SameLine();
  ImGui::TextDisabled("%s, %s at %.2f m, %dx%d, Q %.2f..%.2f", map.target.c_str(), to_string(map.request.plane),
                      map.request.level_m, map.columns, map.rows, map.q_min, map.q_max);
  const float spacing = ImGui::GetStyle().ItemSpacing.x;
  const float size = std::min((ImGui::GetContentRegionAvail().x - (kImageColumns - 1) * spacing) / kImageColumns, 150.0f);
  for (int i = 0; i < kQmapImages; ++i) {
    ImGui::BeginGroup();
    if (i < kActionCount)
      ImGui::Text("Q, action %d", i);
    else
      ImGui::TextUnformatted("greedy action");
    draw_map(ctx, map, ctx.textures.qmap[static_cast<std::size_t>(i)], i, size - 4);
    ImGui::EndGroup();
    if ((i + 1) % kImageColumns != 0) ImGui::SameLine();
  }
}

}  // namespace avt
