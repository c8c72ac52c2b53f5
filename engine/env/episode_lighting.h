#pragma once
// The sky of a scene with a `lighting` block (docs/scene-format.md, "Lighting"): what is fixed
// per episode (the sun's direction in I, its irradiance, whether the Earth is there, drawn
// when the scene randomises them) and what each frame derives from it (the eclipse's dimming,
// the Earth's albedo light), as the renderer's Lighting in the camera frame C.
#include <Eigen/Geometry>
#include <cstdint>

#include "engine/orbit/orbit_sky.h"
#include "engine/render/renderer.h"
#include "engine/scene/scene_spec.h"

namespace avt {

// Fixed for one episode, kept in the episode state (a snapshot carries it).
struct EpisodeLighting {
  Eigen::Vector3d sun_direction_I = Eigen::Vector3d::UnitZ();  // unit, the sunlight's travel direction in I
  double irradiance = 1.0;     // unitless, 1 = 1361 W/m^2 at 1 AU
  bool earth_visible = false;  // the Earth (and its albedo light) is in this episode's sky
};

// Sunlight's travel direction in I for a sun at azimuth/elevation (deg) seen from the target,
// relative to the line of sight from the camera (T_I_C) to p_I_target_m: azimuth 0, elevation 0
// puts the sun straight behind the camera (front-lit), +90 azimuth to the image's right
// (+x of C), 180 behind the target (back-lit); +elevation towards the image's top (-y of C).
Eigen::Vector3d sun_direction_from_line_of_sight(const Eigen::Isometry3d& T_I_C, const Eigen::Vector3d& p_I_target_m,
                                                  double azimuth_deg, double elevation_deg);

// The inverse: the azimuth and elevation (deg) of a sunlight direction in I, azimuth in
// (-180, 180], elevation in [-90, 90] (the studio's sun gizmo turns a given direction).
struct SunAngles {
  double azimuth_deg = 0;    // deg
  double elevation_deg = 0;  // deg
};
SunAngles sun_angles_from_line_of_sight(const Eigen::Isometry3d& T_I_C, const Eigen::Vector3d& p_I_target_m,
                                        const Eigen::Vector3d& sun_direction_I);

// The episode's sun, irradiance and Earth: from the block, or drawn from the randomisation's
// ranges with a generator of its own (seeded from `episode_seed`), so no other draw changes.
EpisodeLighting draw_episode_lighting(const LightingSpec& lighting, const LightingRandomisationSpec* randomise,
                                      const Eigen::Isometry3d& T_I_C, const Eigen::Vector3d& p_I_target_m,
                                      std::uint64_t episode_seed);

// Unitless factor on the sun at time_s: 0 inside [start_s, end_s], linear ramps over
// penumbra_s on each side, 1 elsewhere (and always 1 when end_s <= start_s).
double eclipse_sun_factor(const EclipseSpec& eclipse, double time_s);

// Lit fraction of the Earth's visible disc, (1 + cos alpha) / 2 with alpha the sun-Earth-chaser
// phase angle (the fraction of a sphere's visible disc the sun lights, seen from far away).
double earth_lit_fraction(const Eigen::Vector3d& nadir_I, const Eigen::Vector3d& sun_direction_I);

// The frame's lights in C (R_C_I: I into the camera frame), at episode time time_s. With
// `orbit` (lighting.from_orbit) the sun's direction, the Earth's direction and altitude, and
// under a shadow model the eclipse, are the reference orbit's of this frame; the Earth's
// texture turns with the Earth and the stars stay fixed in E.
Lighting frame_lighting(const LightingSpec& lighting, const EpisodeLighting& episode, const Eigen::Matrix3d& R_C_I,
                        double time_s, const OrbitSky* orbit = nullptr);

}  // namespace avt
