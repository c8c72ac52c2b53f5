#pragma once
// The background behind the targets: the Earth as a textured sphere lit by the sun, with a
// limb glow, and a field of stars fixed in I. Drawn first into each view, writing neither
// depth nor an object id, so depth reads "no return" (0) and the mask 0 wherever only the
// background is seen. Off by default: a renderer that never sees a visible Earth or stars
// makes no GL call for it and loads nothing (images bit-identical to a black sky's).
//
// The Earth is ray-cast per pixel in a full-screen pass, so it is independent of the
// projection's near and far planes (it lies some 10^6 m beyond the far plane).
#include <Eigen/Core>
#include <memory>

#include "engine/render/intrinsics.h"

namespace avt {

inline constexpr double kEarthRadiusM = 6378137.0;  // m, WGS-84 equatorial radius

struct EarthView {
  bool visible = false;                                    // draw the Earth
  Eigen::Vector3d nadir_C{0.0, 0.0, 1.0};                  // unit, camera towards the Earth's centre, in C
  double altitude_m = 500e3;                               // m, the camera's height above the surface (> 0)
  Eigen::Matrix3d R_C_E = Eigen::Matrix3d::Identity();     // Earth-fixed E (x: lon 0, z: north) into C
  double irradiance = 1.0;                                 // unitless sun scale (1: the targets' full sun)
  bool stars = false;                                      // draw the star field
  Eigen::Matrix3d R_C_I = Eigen::Matrix3d::Identity();     // I into C: the stars are fixed in I
  double star_brightness = 0.35;                           // unitless, grey level of the brightest star
};

// The half-angle the Earth's disc subtends from altitude h: asin(R / (R + h)), in rad.
double earth_angular_radius_rad(double altitude_m);

class StarField;
class BackgroundCache;

// Draws an EarthView into the bound framebuffer's current viewport (engine-internal: needs
// the renderer's current GL context). Compiles its shaders when made; reads the Earth's
// texture (assets/earth/earth.png) on the first visible Earth.
class EarthBackground {
 public:
  EarthBackground();
  ~EarthBackground();
  EarthBackground(const EarthBackground&) = delete;
  EarthBackground& operator=(const EarthBackground&) = delete;
  // sun_direction_C: the direction the sunlight travels, in C (the targets' own sun).
  // Leaves depth test and face culling on, blending off, as the renderer draws targets.
  void draw(const Intrinsics& k, const EarthView& view, const Eigen::Vector3d& sun_direction_C);

 private:
  void draw_passes(const Intrinsics& k, const EarthView& view, const Eigen::Vector3d& sun_direction_C);
  void draw_earth(const Intrinsics& k, const EarthView& view, const Eigen::Vector3d& sun_direction_C);
  struct Gl;  // the Earth's program, its texture and an empty vertex array (GL)
  std::unique_ptr<Gl> gl_;
  std::unique_ptr<StarField> stars_;
  std::unique_ptr<BackgroundCache> cache_;  // the last image, blitted while its inputs stay the same
};

}  // namespace avt
