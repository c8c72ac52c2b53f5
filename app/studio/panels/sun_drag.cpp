#include "app/studio/panels/sun_drag.h"

#include <algorithm>
#include <cmath>

namespace avt {

SunAngles dragged_sun_angles(const SunAngles& start, double dx_px, double dy_px) {
  double azimuth_deg = std::remainder(start.azimuth_deg + kSunDegPerPx * dx_px, 360.0);
  if (azimuth_deg <= -180.0) azimuth_deg += 360.0;
  // Screen y points down: a drag up raises the sun.
  const double elevation_deg = std::clamp(start.elevation_deg - kSunDegPerPx * dy_px, -90.0, 90.0);
  return {azimuth_deg, elevation_deg};
}

SunAngles sun_angles_of(const LightingSpec& lighting, const SkyView& sky) {
  if (lighting.sun_direction_I.squaredNorm() > 0)
    return sun_angles_from_line_of_sight(sky.T_I_C0, sky.p_I_target0_m, lighting.sun_direction_I);
  return {lighting.sun_azimuth_deg, lighting.sun_elevation_deg};
}

void set_sun_angles(LightingSpec& lighting, const SunAngles& angles, const SkyView& sky) {
  if (lighting.sun_direction_I.squaredNorm() > 0) {
    lighting.sun_direction_I =
        sun_direction_from_line_of_sight(sky.T_I_C0, sky.p_I_target0_m, angles.azimuth_deg, angles.elevation_deg);
    return;
  }
  lighting.sun_azimuth_deg = angles.azimuth_deg;
  lighting.sun_elevation_deg = angles.elevation_deg;
}

Eigen::Vector3d sun_direction_of(const LightingSpec& lighting, const SkyView& sky) {
  if (lighting.sun_direction_I.squaredNorm() > 0) return lighting.sun_direction_I.normalized();
  return sun_direction_from_line_of_sight(sky.T_I_C0, sky.p_I_target0_m, lighting.sun_azimuth_deg,
                                          lighting.sun_elevation_deg);
}

void SunDrag::begin(const UiModel& model, const SkyView& sky, ImVec2 mouse) {
  if (!model.draft().lighting) return;
  active_ = true;
  press_ = mouse;
  sky_ = sky;
  start_ = sent_ = sun_angles_of(*model.draft().lighting, sky);
}

void SunDrag::update(const PanelContext& ctx, ImVec2 mouse) {
  SceneSpec scene = ctx.model.draft();
  if (!active_ || !scene.lighting) return;
  const SunAngles angles = dragged_sun_angles(start_, mouse.x - press_.x, mouse.y - press_.y);
  if (angles.azimuth_deg == sent_.azimuth_deg && angles.elevation_deg == sent_.elevation_deg) return;
  set_sun_angles(*scene.lighting, angles, sky_);
  sent_ = angles;
  ctx.emit(ui::EditScene{scene});
}

}  // namespace avt
