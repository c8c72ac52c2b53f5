#include "app/studio/panels/view_projector.h"

namespace avt {

ViewProjector::ViewProjector(const Eigen::Isometry3d& T_I_V, const Intrinsics& k, ImVec2 origin_px, float scale)
    : T_V_I_(T_I_V.inverse()), k_(k), origin_(origin_px), scale_(scale) {}

ImVec2 ViewProjector::pixel(double u, double v) const {
  return ImVec2(origin_.x + static_cast<float>(u) * scale_, origin_.y + static_cast<float>(v) * scale_);
}

ImVec2 ViewProjector::to_screen(const Eigen::Vector3d& p_V) const {
  const Eigen::Vector2d uv = k_.project(p_V);
  return pixel(uv.x(), uv.y());
}

Eigen::Vector3d ViewProjector::unproject(ImVec2 screen, double depth_m) const {
  const double u = (screen.x - origin_.x) / scale_, v = (screen.y - origin_.y) / scale_;
  return T_V_I_.inverse() * k_.back_project(u, v, depth_m);
}

std::optional<ImVec2> ViewProjector::point(const Eigen::Vector3d& p_I) const {
  const Eigen::Vector3d p_V = T_V_I_ * p_I;
  if (p_V.z() <= k_.near_m) return std::nullopt;
  return to_screen(p_V);
}

void ViewProjector::line(ImDrawList& list, const Eigen::Vector3d& a_I, const Eigen::Vector3d& b_I, ImU32 colour,
                         float thickness) const {
  Eigen::Vector3d a = T_V_I_ * a_I, b = T_V_I_ * b_I;
  const double near = k_.near_m;
  if (a.z() <= near && b.z() <= near) return;
  // Move the end behind the near plane onto it.
  if (a.z() <= near) a = b + (a - b) * ((b.z() - near) / (b.z() - a.z()));
  if (b.z() <= near) b = a + (b - a) * ((a.z() - near) / (a.z() - b.z()));
  list.AddLine(to_screen(a), to_screen(b), colour, thickness);
}

}  // namespace avt
