#pragma once
// Pinhole camera intrinsics from paper Eq. 4: fx = W / (2 tan(ax/2)), cx = W/2.
// Pixel convention: u runs from the image's left edge (pixel i spans [i, i+1)), v from the
// top edge, so (cx, cy) = (W/2, H/2) is exactly the optical centre.
#include <Eigen/Core>

#include "engine/scene/scene_spec.h"

namespace avt {

struct Intrinsics {
  double fx = 0;       // px, focal length along u
  double fy = 0;       // px, focal length along v
  double cx = 0;       // px, principal point u
  double cy = 0;       // px, principal point v
  int width_px = 0;    // px
  int height_px = 0;   // px
  double near_m = 0;   // m, near clip plane
  double far_m = 0;    // m, far clip plane

  static Intrinsics from_camera(const CameraSpec& camera);
  // The same view at `factor` times the pixels per axis (focal lengths and principal point
  // scale with them): what a supersampled camera renders before it averages down.
  Intrinsics scaled(int factor) const;

  // The 3x3 matrix M_intr of Eq. 4.
  Eigen::Matrix3d matrix() const;
  // Pixel (u, v) of a point in C; z must be > 0.
  Eigen::Vector2d project(const Eigen::Vector3d& p_C) const;
  // Point in C seen at pixel (u, v) with depth z along the optical axis (Eq. 10).
  Eigen::Vector3d back_project(double u, double v, double z_m) const;
  // True when the point lies inside the view pyramid between the clip planes (DESIGN.md).
  bool in_view(const Eigen::Vector3d& p_C) const;
};

}  // namespace avt
