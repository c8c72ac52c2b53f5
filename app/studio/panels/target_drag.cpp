#include "app/studio/panels/target_drag.h"

#include <cstdio>

namespace avt {

namespace {
const ImU32 kArrowColour = IM_COL32(120, 220, 255, 255);
const ImU32 kSpringColour = IM_COL32(255, 90, 70, 255);
}  // namespace

Eigen::Vector3d TargetDrag::under_mouse_I(const ViewProjector& view, ImVec2 mouse) const {
  return view.unproject(mouse, depth_m_);
}

void TargetDrag::begin(Kind kind, int index, const Eigen::Vector3d& p_I, const ViewProjector& view, ImVec2 mouse) {
  kind_ = kind;
  index_ = index;
  depth_m_ = view.depth_of(p_I);
  p_I_ = p_I;
  grab_offset_I_ = p_I - under_mouse_I(view, mouse);
  tip_I_ = p_I;
  last_mouse_ = mouse;
  force_I_N_.setZero();
}

void TargetDrag::update(const PanelContext& ctx, const ViewProjector& view, ImVec2 mouse, bool along_depth) {
  const SimSnapshot& s = ctx.snapshot;
  switch (kind_) {
    case Kind::None:
      return;
    case Kind::Move: {
      if (mouse.x == last_mouse_.x && mouse.y == last_mouse_.y) return;
      if (along_depth) {
        // Up moves away, down towards the viewer, at the plane's metres per pixel.
        const std::optional<ImVec2> seen = view.point(p_I_);
        if (!seen) return;
        const ImVec2 at = *seen;
        depth_m_ = std::max(0.5, depth_m_ - (mouse.y - last_mouse_.y) * view.metres_per_px(depth_m_));
        p_I_ = view.unproject(at, depth_m_);
        grab_offset_I_ = p_I_ - under_mouse_I(view, mouse);
      } else {
        p_I_ = under_mouse_I(view, mouse) + grab_offset_I_;
      }
      last_mouse_ = mouse;
      ctx.emit(ui::PlaceTarget{in_C(s, p_I_), index_});
      return;
    }
    case Kind::Velocity:
      tip_I_ = under_mouse_I(view, mouse);
      return;
    case Kind::Push: {
      // A spring from the target as it moves now to the point under the mouse.
      if (index_ >= static_cast<int>(s.info.targets.size())) return;
      const Eigen::Vector3d target_I = s.info.targets[static_cast<std::size_t>(index_)].p_I_m;
      depth_m_ = view.depth_of(target_I);
      tip_I_ = under_mouse_I(view, mouse);
      const auto& targets = ctx.model.running().targets;
      const double mass_kg = index_ < static_cast<int>(targets.size()) ? targets[static_cast<std::size_t>(index_)].mass_kg : 1;
      const Eigen::Vector3d force_I_N = mass_kg * kPushStiffness * (tip_I_ - target_I);
      // Sent when it changes (a paused simulation's target stays where it is).
      if ((force_I_N - force_I_N_).norm() < 1e-6) return;
      force_I_N_ = force_I_N;
      ctx.emit(ui::PushTarget{index_, force_I_N_});
      return;
    }
  }
}

void TargetDrag::end(const PanelContext& ctx, bool moved) {
  const Kind kind = kind_;
  kind_ = Kind::None;
  if (kind == Kind::Push) {
    ctx.emit(ui::PushTarget{index_, Eigen::Vector3d::Zero()});
    return;
  }
  if (!moved || index_ >= static_cast<int>(ctx.model.draft().targets.size())) return;
  // The drag becomes the target's fixed start in the draft (applied at the next reset).
  SceneSpec scene = ctx.model.draft();
  InitialStateSpec& initial = scene.targets[static_cast<std::size_t>(index_)].initial;
  const SimSnapshot& s = ctx.snapshot;
  initial.random = false;
  if (kind == Kind::Move) initial.p_C_T_m = in_C(s, p_I_);
  if (kind == Kind::Velocity) initial.v_C_T_mps = s.T_I_C.linear().transpose() * (tip_I_ - p_I_) / 1.0;
  ctx.emit(ui::EditScene{scene});
}

void TargetDrag::draw(ImDrawList& list, const ViewProjector& view, const SimSnapshot& s) const {
  char label[64];
  if (kind_ == Kind::Velocity) {
    view.line(list, p_I_, tip_I_, kArrowColour, 2.5f);
    if (const auto tip = view.point(tip_I_)) {
      list.AddCircleFilled(*tip, 4, kArrowColour);
      std::snprintf(label, sizeof label, "v %.2f m/s", (tip_I_ - p_I_).norm());
      list.AddText(ImVec2(tip->x + 8, tip->y - 7), kArrowColour, label);
    }
  }
  if (kind_ == Kind::Push && index_ < static_cast<int>(s.info.targets.size())) {
    view.line(list, s.info.targets[static_cast<std::size_t>(index_)].p_I_m, tip_I_, kSpringColour, 2.0f);
    if (const auto tip = view.point(tip_I_)) {
      std::snprintf(label, sizeof label, "push %.0f N", force_I_N_.norm());
      list.AddText(ImVec2(tip->x + 8, tip->y - 7), kSpringColour, label);
    }
  }
}

}  // namespace avt
