#pragma once
// Direct manipulation of a target in the observer view (docs/studio.md, "Observer"):
//   left drag on a target        moves it in the plane facing the view (Shift held: along the
//                                view's depth instead), live in the running episode, and on
//                                release fixes its start there in the scene (one undoable edit);
//   right drag on a target       draws an arrow from it, the initial velocity it gets on release
//                                (the arrow's tip is where it would be after one second);
//   Ctrl + left drag on a target pushes the running target towards the mouse with a spring
//                                force (its mass x kPushStiffness x the distance), as MuJoCo's
//                                simulate perturbs bodies; it shows in the telemetry and the
//                                trajectory CSV.
#include <imgui.h>

#include <Eigen/Geometry>

#include "app/studio/panels/panel_context.h"
#include "app/studio/panels/view_projector.h"

namespace avt {

class TargetDrag {
 public:
  enum class Kind { None, Move, Velocity, Push };
  static constexpr double kPushStiffness = 2.0;  // 1/s^2: N per kg of target per metre to the mouse

  // A button went down on target `index`, drawn at p_I.
  void begin(Kind kind, int index, const Eigen::Vector3d& p_I, const ViewProjector& view, ImVec2 mouse);
  // A frame of the drag: the live intents (placing the target, pushing it).
  void update(const PanelContext& ctx, const ViewProjector& view, ImVec2 mouse, bool along_depth);
  // The button went up after `moved` (false: a click): the scene edit, or letting go.
  void end(const PanelContext& ctx, bool moved);
  // The arrow or spring being dragged.
  void draw(ImDrawList& list, const ViewProjector& view, const SimSnapshot& snapshot) const;
  bool active() const { return kind_ != Kind::None; }

 private:
  Eigen::Vector3d under_mouse_I(const ViewProjector& view, ImVec2 mouse) const;
  // A point in I in the chaser camera frame C of the latest snapshot.
  static Eigen::Vector3d in_C(const SimSnapshot& s, const Eigen::Vector3d& p_I) { return s.T_I_C.inverse() * p_I; }

  Kind kind_ = Kind::None;
  int index_ = 0;                                        // the target held
  double depth_m_ = 0;                                   // m, its depth along the view's axis
  Eigen::Vector3d grab_offset_I_ = Eigen::Vector3d::Zero();  // m, target centre minus the point grabbed
  Eigen::Vector3d p_I_ = Eigen::Vector3d::Zero();            // m, where a moved target is now
  Eigen::Vector3d tip_I_ = Eigen::Vector3d::Zero();          // m, the arrow's or spring's end
  ImVec2 last_mouse_{0, 0};                              // px, for Shift's depth motion
  Eigen::Vector3d force_I_N_ = Eigen::Vector3d::Zero();  // N, the push sent last
};

}  // namespace avt
