#include "app/studio/panels/camera_panel.h"

#include <algorithm>

#include "app/studio/panels/panel_window.h"
#include "app/studio/panels/view_projector.h"
#include "app/studio/widgets/named_widgets.h"

namespace avt {

namespace {

const ImU32 kAgentColour = IM_COL32(255, 210, 40, 255);   // tracker box, estimate
const ImU32 kTruthColour = IM_COL32(80, 230, 110, 255);   // ground truth
const ImU32 kRStarColour = IM_COL32(255, 255, 255, 160);  // where the target should be

void draw_cross(ImDrawList& list, ImVec2 c, float r, ImU32 colour) {
  list.AddLine(ImVec2(c.x - r, c.y), ImVec2(c.x + r, c.y), colour, 2);
  list.AddLine(ImVec2(c.x, c.y - r), ImVec2(c.x, c.y + r), colour, 2);
}

// Points are given in C, so the projector's "world" is C itself (identity pose).
void draw_overlays(const PanelContext& ctx, const ViewProjector& view) {
  ImDrawList& list = *ImGui::GetWindowDrawList();
  const SimSnapshot& s = ctx.snapshot;
  const ViewOptions& options = ctx.model.view();
  if (const auto p = view.point(s.r_star_m)) list.AddCircle(*p, 6, kRStarColour, 16, 1.5f);
  if (options.ground_truth_box && s.info.bbox.area() > 0) {
    const PixelRect& b = s.info.bbox;
    list.AddRect(view.pixel(b.x, b.y), view.pixel(b.x + b.width, b.y + b.height), kTruthColour, 0, 0, 1.5f);
    if (const auto p = view.point(s.info.p_C_T_m)) draw_cross(list, *p, 4, kTruthColour);
  }
  if (options.agent_overlay) {
    const cv::Rect2d& b = s.telemetry.box;
    if (b.area() > 0) list.AddRect(view.pixel(b.x, b.y), view.pixel(b.x + b.width, b.y + b.height), kAgentColour, 0, 0, 2);
    if (s.telemetry.has_estimate)
      if (const auto p = view.point(s.telemetry.p_C_T_estimate)) draw_cross(list, *p, 6, kAgentColour);
  }
}

// One camera image scaled to `side` px, with the overlays on top.
void draw_image(const PanelContext& ctx, const TextureView& texture, float side) {
  if (texture.empty()) {
    ImGui::Dummy(ImVec2(side, side));
    return;
  }
  const float scale = side / static_cast<float>(std::max(texture.width_px, texture.height_px));
  ImGui::Image(texture.id, ImVec2(texture.width_px * scale, texture.height_px * scale));
  draw_overlays(ctx, ViewProjector(Eigen::Isometry3d::Identity(), ctx.snapshot.camera, ImGui::GetItemRectMin(), scale));
}

}  // namespace

void draw_camera_panel(const PanelContext& ctx, const PanelRect& rect) {
  PanelWindow window("Chaser camera", rect, ImGuiWindowFlags_NoScrollbar);
  if (!window.visible()) return;
  const float side = (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x) / 2;
  draw_image(ctx, ctx.textures.camera, side);
  ImGui::SameLine();
  draw_image(ctx, ctx.textures.depth, side);

  // Overlay toggles.
  ViewOptions view = ctx.model.view();
  bool changed = named_checkbox(ctx.widgets, "camera/agent-overlay", "agent box + estimate", &view.agent_overlay);
  ImGui::SameLine();
  changed |= named_checkbox(ctx.widgets, "camera/truth-box", "ground-truth box", &view.ground_truth_box);
  if (changed) ctx.emit(ui::SetView{view});
  const SimSnapshot& s = ctx.snapshot;
  ImGui::Text("RGB | depth 0..%.0f m   e %.2f m   %s", s.camera.far_m, s.info.error_m,
              s.info.in_view ? "in view" : "OUT OF VIEW");
}

}  // namespace avt
