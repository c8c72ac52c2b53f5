#include "engine/env/episode_lighting.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "engine/env/episode_seeds.h"

namespace avt {

namespace {

constexpr double kEarthRadiusKm = 6378.137;
// Tint of the light the Earth reflects (oceans and clouds: bluish white), unitless per channel.
const Eigen::Vector3d kEarthTint(0.62, 0.78, 1.0);

double radians(double deg) { return deg * std::numbers::pi / 180.0; }

}  // namespace

namespace {
// The line-of-sight frame: forward to the target, up the image's -y made square to it, right.
struct LineOfSight {
  Eigen::Vector3d forward, up, right;  // unit, in I
};
LineOfSight line_of_sight(const Eigen::Isometry3d& T_I_C, const Eigen::Vector3d& p_I_target_m) {
  LineOfSight f;
  f.forward = p_I_target_m - T_I_C.translation();
  f.forward = f.forward.norm() > 1e-9 ? f.forward.normalized() : Eigen::Vector3d(T_I_C.linear().col(2));
  f.up = -T_I_C.linear().col(1);
  f.up = (f.up - f.up.dot(f.forward) * f.forward);
  if (f.up.norm() < 1e-9) f.up = T_I_C.linear().col(0).cross(f.forward);
  f.up.normalize();
  f.right = f.forward.cross(f.up);
  return f;
}
}  // namespace

Eigen::Vector3d sun_direction_from_line_of_sight(const Eigen::Isometry3d& T_I_C, const Eigen::Vector3d& p_I_target_m,
                                                  double azimuth_deg, double elevation_deg) {
  const LineOfSight f = line_of_sight(T_I_C, p_I_target_m);
  const double az = radians(azimuth_deg), el = radians(elevation_deg);
  // Towards the sun, from the target; the light travels the other way.
  const Eigen::Vector3d to_sun = std::cos(el) * (-std::cos(az) * f.forward + std::sin(az) * f.right) + std::sin(el) * f.up;
  return -to_sun.normalized();
}

SunAngles sun_angles_from_line_of_sight(const Eigen::Isometry3d& T_I_C, const Eigen::Vector3d& p_I_target_m,
                                        const Eigen::Vector3d& sun_direction_I) {
  const LineOfSight f = line_of_sight(T_I_C, p_I_target_m);
  const Eigen::Vector3d to_sun = -sun_direction_I.normalized();
  constexpr double kDegPerRad = 180.0 / std::numbers::pi;
  double azimuth_deg = std::atan2(to_sun.dot(f.right), -to_sun.dot(f.forward)) * kDegPerRad;
  if (azimuth_deg <= -180.0) azimuth_deg += 360.0;  // atan2(-0, -1): straight behind is +180
  return {azimuth_deg, std::asin(std::clamp(to_sun.dot(f.up), -1.0, 1.0)) * kDegPerRad};
}

EpisodeLighting draw_episode_lighting(const LightingSpec& lighting, const LightingRandomisationSpec* randomise,
                                      const Eigen::Isometry3d& T_I_C, const Eigen::Vector3d& p_I_target_m,
                                      std::uint64_t episode_seed) {
  EpisodeLighting e;
  e.irradiance = lighting.irradiance;
  e.earth_visible = lighting.earth.visible;
  double azimuth_deg = lighting.sun_azimuth_deg, elevation_deg = lighting.sun_elevation_deg;
  const bool fixed_in_I = lighting.sun_direction_I.squaredNorm() > 0;
  if (randomise != nullptr) {
    // Its own stream: the episode's generator (initial state, perturbations) draws as before.
    std::mt19937_64 rng(randomisation_seed(episode_seed, kLightingRandomisationStream));
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const auto between = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
    azimuth_deg = between(randomise->sun_azimuth_min_deg, randomise->sun_azimuth_max_deg);
    elevation_deg = between(randomise->sun_elevation_min_deg, randomise->sun_elevation_max_deg);
    e.irradiance = between(randomise->irradiance_min, randomise->irradiance_max);
    e.earth_visible = unit(rng) < randomise->earth_visible_probability;
  }
  e.sun_direction_I = fixed_in_I && randomise == nullptr
                          ? lighting.sun_direction_I.normalized()
                          : sun_direction_from_line_of_sight(T_I_C, p_I_target_m, azimuth_deg, elevation_deg);
  return e;
}

double eclipse_sun_factor(const EclipseSpec& eclipse, double time_s) {
  if (eclipse.end_s <= eclipse.start_s) return 1.0;
  if (time_s >= eclipse.start_s && time_s <= eclipse.end_s) return 0.0;
  if (eclipse.penumbra_s <= 0) return 1.0;
  const double from_umbra_s = time_s < eclipse.start_s ? eclipse.start_s - time_s : time_s - eclipse.end_s;
  return std::clamp(from_umbra_s / eclipse.penumbra_s, 0.0, 1.0);
}

double earth_lit_fraction(const Eigen::Vector3d& nadir_I, const Eigen::Vector3d& sun_direction_I) {
  // cos alpha = (Earth -> chaser) . (Earth -> sun) = (-nadir) . (-sun travel).
  const double cos_phase = nadir_I.normalized().dot(sun_direction_I.normalized());
  return 0.5 * (1.0 + cos_phase);
}

Lighting frame_lighting(const LightingSpec& lighting, const EpisodeLighting& episode, const Eigen::Matrix3d& R_C_I,
                        double time_s, const OrbitSky* orbit) {
  // What the orbit decides, or the block's fixed sky.
  const EarthSpec& earth = lighting.earth;
  const Eigen::Vector3d sun_direction_I = orbit != nullptr ? orbit->sun_direction_I : episode.sun_direction_I;
  const Eigen::Vector3d nadir_I = orbit != nullptr ? orbit->nadir_I : earth.nadir_I.normalized();
  const double altitude_km = orbit != nullptr ? orbit->altitude_m * 1e-3 : earth.altitude_km;
  const double eclipse = orbit != nullptr && lighting.eclipse.model != EclipseModel::Schedule
                             ? orbit->sun_factor
                             : eclipse_sun_factor(lighting.eclipse, time_s);
  Lighting l;
  l.physical = true;
  l.sun_direction_C = R_C_I * sun_direction_I;
  l.sun_scale = episode.irradiance * eclipse;
  l.ambient = lighting.ambient;
  l.specular = lighting.specular;
  l.shadows = lighting.shadows;
  l.albedo_direction_C = R_C_I * -nadir_I;
  if (episode.earth_visible) {
    // A sphere's view factor from a small plate facing it: (R / (R + h))^2.
    const double view_factor = std::pow(kEarthRadiusKm / (kEarthRadiusKm + altitude_km), 2);
    // (earth_lit_fraction normalises the block's nadir itself: the same bits as before the orbit.)
    const Eigen::Vector3d& phase_nadir_I = orbit != nullptr ? orbit->nadir_I : earth.nadir_I;
    const double share =
        episode.irradiance * earth.albedo * view_factor * earth_lit_fraction(phase_nadir_I, sun_direction_I);
    l.albedo_rgb = share * kEarthTint;
  }
  // The Earth's disc behind the targets (engine/render/earth_background.h), lit by the same sun.
  // A fixed sky's Earth does not turn under the chaser within an episode (its texture frame is
  // I's); the orbit's turns at the Earth's rate, and its stars are fixed in E.
  l.earth.visible = episode.earth_visible;
  l.earth.nadir_C = R_C_I * nadir_I;
  l.earth.altitude_m = altitude_km * 1e3;
  l.earth.R_C_E = orbit != nullptr ? Eigen::Matrix3d(R_C_I * orbit->R_I_F) : R_C_I;
  l.earth.irradiance = l.sun_scale;
  l.earth.stars = lighting.stars;
  l.earth.R_C_I = orbit != nullptr ? Eigen::Matrix3d(R_C_I * orbit->R_I_E) : R_C_I;
  return l;
}

}  // namespace avt
