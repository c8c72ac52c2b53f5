#include "app/studio/panels/observer_panel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/studio/panels/panel_window.h"
#include "app/studio/panels/view_projector.h"
#include "app/studio/widgets/named_widgets.h"

namespace avt {

namespace {

constexpr float kClickTolerancePx = 3;   // px a click may move and still select
const ImU32 kFrustumColour = IM_COL32(255, 210, 40, 200);
const ImU32 kChaserPathColour = IM_COL32(90, 170, 255, 220);
const ImU32 kTargetPathColour = IM_COL32(255, 120, 90, 220);
const ImU32 kRStarColour = IM_COL32(255, 255, 255, 220);
const ImU32 kSelectionColour = IM_COL32(80, 230, 110, 255);

// The mask id the engine draws target i with (engine/env/environment.cpp: i + 1).
int target_index_of_mask_id(int id, int target_count) { return id >= 1 && id <= target_count ? id - 1 : -1; }

// A polyline through points in I.
void draw_path(ImDrawList& list, const ViewProjector& view, const std::vector<Eigen::Vector3f>& points, ImU32 colour) {
  for (std::size_t i = 1; i < points.size(); ++i)
    view.line(list, points[i - 1].cast<double>(), points[i].cast<double>(), colour, 1.5f);
}

// The chaser camera's view pyramid out to `depth_m`, and its cross-section at r*'s depth.
void draw_frustum(ImDrawList& list, const ViewProjector& view, const SimSnapshot& s, double depth_m) {
  const Intrinsics& k = s.camera;
  const Eigen::Vector3d apex_I = s.T_I_C.translation();
  const double corners_px[4][2] = {{0, 0}, {double(k.width_px), 0}, {double(k.width_px), double(k.height_px)},
                                   {0, double(k.height_px)}};
  Eigen::Vector3d far_I[4], mid_I[4];
  for (int c = 0; c < 4; ++c) {
    far_I[c] = s.T_I_C * k.back_project(corners_px[c][0], corners_px[c][1], depth_m);
    mid_I[c] = s.T_I_C * k.back_project(corners_px[c][0], corners_px[c][1], s.r_star_m.z());
  }
  for (int c = 0; c < 4; ++c) {
    view.line(list, apex_I, far_I[c], kFrustumColour, 1.0f);
    view.line(list, far_I[c], far_I[(c + 1) % 4], kFrustumColour, 1.0f);
    view.line(list, mid_I[c], mid_I[(c + 1) % 4], kFrustumColour, 1.5f);
  }
}

// I's axes at the origin (x red, y green, z blue; 1 m) and the r* marker.
void draw_axes_and_r_star(ImDrawList& list, const ViewProjector& view, const SimSnapshot& s) {
  const Eigen::Vector3d o = Eigen::Vector3d::Zero();
  view.line(list, o, Eigen::Vector3d::UnitX(), IM_COL32(230, 60, 60, 255), 2);
  view.line(list, o, Eigen::Vector3d::UnitY(), IM_COL32(60, 200, 60, 255), 2);
  view.line(list, o, Eigen::Vector3d::UnitZ(), IM_COL32(70, 110, 255, 255), 2);
  if (const auto p = view.point(s.T_I_C * s.r_star_m)) {
    list.AddCircle(*p, 7, kRStarColour, 16, 1.5f);
    list.AddText(ImVec2(p->x + 9, p->y - 7), kRStarColour, "r*");
  }
}

}  // namespace

void ObserverPanel::draw(const PanelContext& ctx, const PanelRect& rect) {
  PanelWindow window("Observer", rect, ImGuiWindowFlags_NoScrollbar);
  if (!window.visible()) return;
  const UiModel& m = ctx.model;

  // View toolbar.
  OrbitCamera orbit = m.orbit();
  if (named_checkbox(ctx.widgets, "observer/follow", "follow", &orbit.follow)) {
    orbit.pan_I_m.setZero();
    ctx.emit(ui::SetOrbit{orbit});
  }
  ImGui::SameLine();
  if (named_button(ctx.widgets, "observer/reset-view", "reset view")) ctx.emit(ui::SetOrbit{OrbitCamera{}});
  ViewOptions view = m.view();
  bool changed = false;
  ImGui::SameLine();
  changed |= named_checkbox(ctx.widgets, "observer/frustum", "frustum", &view.frustum);
  ImGui::SameLine();
  changed |= named_checkbox(ctx.widgets, "observer/paths", "paths", &view.trajectories);
  ImGui::SameLine();
  changed |= named_checkbox(ctx.widgets, "observer/axes", "axes, r*", &view.axes);
  ImGui::SameLine();
  changed |= named_checkbox(ctx.widgets, "observer/lvlh", "LVLH", &view.lvlh);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("the reference orbit's LVLH axes at the target (x radial, y along-track, z normal),\n"
                      "the direction of flight and the nadir towards the Earth");
  ImGui::SameLine();
  changed |= named_checkbox(ctx.widgets, "observer/sun-line", "sun", &view.sun_line);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the sun line from the target; drag its sun to turn it (lit scenes)");
  if (changed) ctx.emit(ui::SetView{view});

  // The rendered view, as large as fits, centred.
  const TextureView& texture = ctx.textures.observer;
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  if (texture.empty()) return;
  const float scale = std::min(avail.x / texture.width_px, (avail.y - 4) / texture.height_px);
  const ImVec2 size(texture.width_px * scale, texture.height_px * scale);
  ImGui::SetCursorPosX(ImGui::GetCursorPosX() + (avail.x - size.x) / 2);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::Image(texture.id, size);
  // An invisible button over the image takes the mouse for orbit, pan and pick.
  ImGui::SetCursorScreenPos(origin);
  ImGui::InvisibleButton("##observer-view", size,
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  ctx.widgets.mark("observer/view");
  handle_mouse(ctx, origin, scale);
  draw_overlays(ctx, origin, scale);
}

int ObserverPanel::target_under(const SimSnapshot& s, ImVec2 mouse, ImVec2 origin, float scale) {
  if (s.observer_mask.empty()) return -1;
  const int u = static_cast<int>((mouse.x - origin.x) / scale);
  const int v = static_cast<int>((mouse.y - origin.y) / scale);
  if (u < 0 || v < 0 || u >= s.observer_mask.cols || v >= s.observer_mask.rows) return -1;
  return target_index_of_mask_id(s.observer_mask.at<std::uint8_t>(v, u), s.target_count);
}

void ObserverPanel::mark_targets(const PanelContext& ctx, const ViewProjector& view) {
  constexpr float kSpotPx = 6;  // px, half the side of a target's spot
  for (std::size_t i = 0; i < ctx.snapshot.info.targets.size(); ++i)
    if (const auto p = view.point(ctx.snapshot.info.targets[i].p_I_m))
      ctx.widgets.mark_rect("observer/target-" + std::to_string(i),
                            WidgetRect{p->x - kSpotPx, p->y - kSpotPx, 2 * kSpotPx, 2 * kSpotPx});
}

SkyOverlay ObserverPanel::sky_overlay_of(const PanelContext& ctx) const {
  const SimSnapshot& s = ctx.snapshot;
  const std::optional<LightingSpec>& lighting = ctx.model.draft().lighting;
  const Eigen::Vector3d sun_I =
      sun_drag_.active() && lighting ? sun_direction_of(*lighting, s.sky) : s.sky.sun_direction_I;
  const Eigen::Vector3d target_I = s.info.targets.empty() ? Eigen::Vector3d::Zero() : s.info.targets[0].p_I_m;
  return sky_overlay(s.sky, target_I, s.info.chaser.p_I_m, sun_I);
}

bool ObserverPanel::on_sun_gizmo(const PanelContext& ctx, const ViewProjector& view, ImVec2 mouse) const {
  constexpr float kGrabRadiusPx = 12;
  if (!ctx.model.view().sun_line || !ctx.model.draft().lighting) return false;
  const auto p = view.point(sky_overlay_of(ctx).sun.to_I_m);
  return p && std::hypot(mouse.x - p->x, mouse.y - p->y) <= kGrabRadiusPx;
}

void ObserverPanel::handle_mouse(const PanelContext& ctx, ImVec2 origin, float scale) {
  const ViewProjector view(ctx.snapshot.T_I_O, ctx.snapshot.observer, origin, scale);
  mark_targets(ctx, view);
  // One gesture at a time: the sun gizmo, then a grabbed target, then the camera.
  if (handle_sun_drag(ctx, view)) return;
  if (handle_target_drag(ctx, view, origin, scale)) return;
  handle_camera(ctx, scale);
  // A left click that did not drag picks the target under the mouse in the id mask.
  const ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsItemDeactivated() && dragged_px_ < kClickTolerancePx && ImGui::IsMouseReleased(ImGuiMouseButton_Left))
    select_target_under(ctx, io.MousePos, origin, scale);
}

bool ObserverPanel::handle_sun_drag(const PanelContext& ctx, const ViewProjector& view) {
  const ImGuiIO& io = ImGui::GetIO();
  // The sun gizmo, as a named spot for scripts.
  if (ctx.model.view().sun_line)
    if (const auto p = view.point(sky_overlay_of(ctx).sun.to_I_m))
      ctx.widgets.mark_rect("observer/sun", WidgetRect{p->x - 6, p->y - 6, 12, 12});
  if (ImGui::IsItemActivated() && io.MouseDown[ImGuiMouseButton_Left] && on_sun_gizmo(ctx, view, io.MousePos))
    sun_drag_.begin(ctx.model, ctx.snapshot.sky, io.MousePos);
  if (!sun_drag_.active()) return false;
  if (ImGui::IsItemActive()) sun_drag_.update(ctx, io.MousePos);
  if (ImGui::IsItemDeactivated()) sun_drag_.end();
  return true;
}

bool ObserverPanel::handle_target_drag(const PanelContext& ctx, const ViewProjector& view, ImVec2 origin,
                                       float scale) {
  const ImGuiIO& io = ImGui::GetIO();
  const SimSnapshot& s = ctx.snapshot;
  if (ImGui::IsItemActivated()) {
    dragged_px_ = 0;
    // A press on a target grabs it: left moves (Ctrl: pushes), right sets its velocity.
    const int index = target_under(s, io.MousePos, origin, scale);
    if (index >= 0 && index < static_cast<int>(s.info.targets.size())) {
      using Kind = TargetDrag::Kind;
      const Kind kind = io.MouseDown[ImGuiMouseButton_Left] ? (io.KeyCtrl ? Kind::Push : Kind::Move)
                        : io.MouseDown[ImGuiMouseButton_Right] ? Kind::Velocity
                                                               : Kind::None;
      if (kind != Kind::None)
        target_drag_.begin(kind, index, s.info.targets[static_cast<std::size_t>(index)].p_I_m, view, io.MousePos);
    }
  }
  if (!target_drag_.active()) return false;
  if (ImGui::IsItemActive()) {
    dragged_px_ += std::fabs(io.MouseDelta.x) + std::fabs(io.MouseDelta.y);
    target_drag_.update(ctx, view, io.MousePos, io.KeyShift);
  }
  if (ImGui::IsItemDeactivated()) {
    target_drag_.end(ctx, dragged_px_ >= kClickTolerancePx);
    // A press without a drag still selects the target, as a click on the view does.
    if (dragged_px_ < kClickTolerancePx) select_target_under(ctx, io.MousePos, origin, scale);
  }
  return true;
}

void ObserverPanel::handle_camera(const PanelContext& ctx, float scale) {
  const ImGuiIO& io = ImGui::GetIO();
  OrbitCamera orbit = ctx.model.orbit();
  bool moved = false;
  if (ImGui::IsItemActive()) {
    dragged_px_ += std::fabs(io.MouseDelta.x) + std::fabs(io.MouseDelta.y);
    if (io.MouseDelta.x != 0 || io.MouseDelta.y != 0) {
      // Left: orbit. Right or middle: pan, at the image scale of the focus distance.
      if (io.MouseDown[ImGuiMouseButton_Left]) {
        orbit.orbit(io.MouseDelta.x, io.MouseDelta.y);
      } else {
        const double metres_per_px = orbit.distance_m / (ctx.snapshot.observer.fx * scale);
        orbit.pan(io.MouseDelta.x, io.MouseDelta.y, metres_per_px);
      }
      moved = true;
    }
  }
  if (ImGui::IsItemHovered() && io.MouseWheel != 0) {
    orbit.zoom(io.MouseWheel);
    moved = true;
  }
  if (moved) ctx.emit(ui::SetOrbit{orbit});
}

void ObserverPanel::select_target_under(const PanelContext& ctx, ImVec2 mouse, ImVec2 origin, float scale) {
  const int index = target_under(ctx.snapshot, mouse, origin, scale);
  if (index >= 0) ctx.emit(ui::SelectTarget{index});
}

void ObserverPanel::draw_overlays(const PanelContext& ctx, ImVec2 origin, float scale) const {
  const SimSnapshot& s = ctx.snapshot;
  const ViewOptions& view = ctx.model.view();
  ImDrawList& list = *ImGui::GetWindowDrawList();
  const ViewProjector projector(s.T_I_O, s.observer, origin, scale);
  list.PushClipRect(ImGui::GetItemRectMin(), ImGui::GetItemRectMax(), true);
  if (view.axes) draw_axes_and_r_star(list, projector, s);
  if (view.frustum) draw_frustum(list, projector, s, 2 * s.r_star_m.z());
  if (view.trajectories) {
    draw_path(list, projector, s.series.chaser_I_m, kChaserPathColour);
    draw_path(list, projector, s.series.target_I_m, kTargetPathColour);
  }
  target_drag_.draw(list, projector, s);
  if (view.lvlh || view.sun_line) {
    const SkyOverlay sky = sky_overlay_of(ctx);
    if (view.lvlh)
      for (const OverlayLine& line : sky.orbit) draw_overlay_line(list, projector, line);
    if (view.sun_line) {
      draw_overlay_line(list, projector, sky.sun);
      if (const auto p = projector.point(sky.sun.to_I_m)) {
        draw_sun_marker(list, *p, sun_drag_.active());
        if (!ctx.model.draft().lighting)
          list.AddText(ImVec2(p->x + 14, p->y + 6), IM_COL32(255, 220, 60, 200), "(fixed: no lighting block)");
      }
    }
  }
  // The push on the tracked target in the last step, in the telemetry's words.
  if (!s.info.push_I_N.isZero()) {
    char push[64];
    std::snprintf(push, sizeof push, "push (%.0f, %.0f, %.0f) N", s.info.push_I_N.x(), s.info.push_I_N.y(),
                  s.info.push_I_N.z());
    list.AddText(ImVec2(origin.x + 8, origin.y + 8), IM_COL32(255, 90, 70, 255), push);
  }
  // The selected target, labelled at its centre.
  const int selected = ctx.model.selection();
  if (selected < static_cast<int>(s.info.targets.size()))
    if (const auto p = projector.point(s.info.targets[selected].p_I_m)) {
      char label[32];
      std::snprintf(label, sizeof label, "target %d", selected);
      list.AddCircle(*p, 10, kSelectionColour, 20, 2);
      list.AddText(ImVec2(p->x + 12, p->y - 7), kSelectionColour, label);
    }
  list.PopClipRect();
}

}  // namespace avt
