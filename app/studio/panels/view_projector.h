#pragma once
// Draws 3D overlays (frustum, paths, axes, markers) on a rendered view: points in I go through
// the view's pose and intrinsics to screen pixels, lines clipped at the near plane.
#include <imgui.h>

#include <Eigen/Geometry>
#include <optional>

#include "engine/render/intrinsics.h"

namespace avt {

class ViewProjector {
 public:
  // T_I_V: the view camera's pose (OpenCV axes); origin/scale place its image on screen.
  ViewProjector(const Eigen::Isometry3d& T_I_V, const Intrinsics& k, ImVec2 origin_px, float scale);
  // Screen position of a point in I; nullopt when it is behind the near plane.
  std::optional<ImVec2> point(const Eigen::Vector3d& p_I) const;
  // Screen position of image pixel (u, v).
  ImVec2 pixel(double u, double v) const;
  // The point in I seen at screen position `screen`, `depth_m` along the view's axis (z in V).
  Eigen::Vector3d unproject(ImVec2 screen, double depth_m) const;
  // A point's depth along the view's axis (m, z in V).
  double depth_of(const Eigen::Vector3d& p_I) const { return (T_V_I_ * p_I).z(); }
  // Metres per screen pixel at `depth_m` (the plane facing the view there).
  double metres_per_px(double depth_m) const { return depth_m / (k_.fx * scale_); }
  // The part of segment a-b (in I) in front of the near plane.
  void line(ImDrawList& list, const Eigen::Vector3d& a_I, const Eigen::Vector3d& b_I, ImU32 colour,
            float thickness = 1.5f) const;

 private:
  ImVec2 to_screen(const Eigen::Vector3d& p_V) const;

  Eigen::Isometry3d T_V_I_;
  Intrinsics k_;
  ImVec2 origin_;  // px on screen of image pixel (0, 0)
  float scale_;    // screen px per image px
};

}  // namespace avt
