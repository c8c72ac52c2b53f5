#pragma once
// SceneSpec: the editable, serialisable description of a scenario (tier 1 of DESIGN.md).
// Plain data with a default next to every field. Each field's key, unit, range and help stand
// in its struct's table in scene_fields.cpp, which reading, writing and validation walk.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/io/mesh_import_limits.h"

namespace avt {

enum class ActuatorMode { Force, Velocity, Position };

// What an agent's action is: one of the 11 discrete actions, or a point of [-1, 1]^3 that
// scales the actuator's bound per axis of B (SNCOAT's successor, the RAMAVT environment).
enum class ActionSpace { Discrete, Continuous };

// How a target moves from its initial state (paper Eq. 2 and Fig. 16).
enum class MotionPreset {
  None,      // initial velocities as given (or drawn), constant
  Left,      // starts at r*, moves along -x of C
  Right,     // +x of C
  Up,        // -y of C (OpenCV y points down)
  Down,      // +y of C
  Forward,   // +z of C (away from the chaser)
  Backward,  // -z of C (towards the chaser)
  Drift,     // uniform drift with the given velocity, no spin
  Tumble,    // torque-free tumbling with the mesh inertia and a random spin
  // Natural relative motion about the reference orbit ($.orbit, docs/orbit.md); sizes in
  // motion_size_m, the mean motion n from the orbit block (also under model free).
  Ellipse,       // closed 2:1 natural-motion ellipse centred on r*, radial semi-axis motion_size_m
  AlongTrack,    // radial offset motion_size_m from r*, drifting along-track at -1.5 n x
  RadialHop,     // starts at r* with the radial speed that hops motion_size_m along-track in half an orbit
  VBarStation,   // at rest on the V-bar |r*| ahead of the chaser: an equilibrium
  RBarStation,   // at rest on the R-bar |r*| above the chaser: drifts away (x'' = 3 n^2 x)
  RandomOrbit,   // closed ellipse centred on r*, drawn: size and cross-track amplitude U(0, motion_size_m), phases U(0, 2 pi)
};

// How the bodies move relative to each other ($.orbit.model).
enum class OrbitModel {
  Free,     // free-floating in an inertial I (the paper's model)
  Hcw,      // Hill-Clohessy-Wiltshire about a circular reference orbit, I = its LVLH frame
  TwoBody,  // every body in Earth's point-mass field (+ J2), seen in the reference LVLH frame
};

// Which LVLH axis the chaser's camera (and so z of I) looks along ($.orbit.boresight).
enum class Boresight {
  VBar,  // z_I = +y_L (direction of flight), y_I = -x_L (towards the Earth), x_I = -z_L
  RBar,  // z_I = +x_L (radial, away from the Earth), y_I = -y_L, x_I = +z_L
};

// How the chaser's attitude (and so its camera's) moves ($.chaser.attitude).
enum class AttitudeMode {
  Fixed,       // B stays aligned with I (the paper: the chaser only translates)
  Controlled,  // reaction wheels turn B towards each step's pointing command (docs/orbit.md, "Pointing")
};

struct ChaserSpec {
  double mass_kg = 113.9;                  // kg (paper §II-A)
  ActuatorMode actuator = ActuatorMode::Force;
  ActionSpace action_space = ActionSpace::Discrete;
  double max_force_n = 50.0;               // N, |u|inf bound in force mode
  double max_speed_mps = 5.0;              // m/s, |u'|inf bound in velocity mode
  double position_step_m = 0.5;            // m moved per action unit in position mode
  Eigen::Vector3d size_m{1.0, 1.0, 1.0};   // m, collision box edges (x, y, z of B)
  double isp_s = 220.0;                    // s, specific impulse of the propellant (rocket equation)
  AttitudeMode attitude = AttitudeMode::Fixed;
  double max_wheel_torque_nm = 1.0;        // N m, per-axis bound of the reaction wheels' torque on B (controlled)
  double max_body_rate_degps = 6.0;        // deg/s, bound of |w| the attitude controller commands (controlled)
  double attitude_bandwidth_radps = 0.8;   // rad/s, natural frequency w_n of the attitude loop (controlled)
  double attitude_damping = 1.0;           // unitless, damping ratio zeta of the attitude loop (controlled)
  Eigen::Vector3d inertia_kgm2{0.0, 0.0, 0.0};  // kg m^2, principal inertia about x, y, z of B; 0: the solid box's
};

struct CameraSpec {
  int width_px = 256;      // px
  int height_px = 256;     // px
  double fov_x_deg = 60;   // deg, horizontal field of view (alpha_x in Eq. 4)
  double fov_y_deg = 60;   // deg, vertical field of view (alpha_y in Eq. 4)
  double near_m = 0.1;     // m, near clip plane
  double far_m = 20.0;     // m, far clip plane; depth is 0 beyond it
  int supersample = 1;     // renders per axis (1: none), area-averaged down to W x H
};

// Initial state of a target: either fixed values or the paper's random distribution.
struct InitialStateSpec {
  bool random = true;                          // draw from the distribution below
  Eigen::Vector3d p_C_T_m{0.0, 0.0, 5.0};      // m, fixed position in C (random = false)
  Eigen::Vector3d v_C_T_mps{0.0, 0.0, 0.0};    // m/s, fixed linear velocity in C
  Eigen::Vector3d attitude_deg{0.0, 0.0, 0.0}; // deg, fixed roll-pitch-yaw of T in C
  Eigen::Vector3d w_T_degps{0.0, 0.0, 0.0};    // deg/s, fixed angular velocity in T
  double position_std_xy_m = 1.0;              // m, std of x and y in C (random)
  double depth_min_m = 2.0;                    // m, lower bound of z ~ U (random)
  double depth_max_m = 12.0;                   // m, upper bound of z ~ U (random)
  double velocity_std_mps = 0.3;               // m/s, std per axis (random)
  double max_spin_degps = 10.0;                // deg/s, |w| bound per axis (random)
};

struct TargetSpec {
  std::string model;             // library model name (assets/targets/manifest.json)
  std::string mesh_path;         // or a user mesh readable by assimp (relative to the scene)
  double scale = 1.0;            // unitless, applied to the mesh vertices
  double mass_kg = 500.0;        // kg, inertia follows from the mesh at uniform density
  bool tumble = false;           // true: torque-free rigid-body tumbling (gyroscopic terms)
  MotionPreset motion = MotionPreset::None;
  double motion_speed_mps = 0.3; // m/s, speed of the Fig. 16 motion patterns
  double motion_size_m = 1.0;    // m, size of the orbital motion presets (ellipse, drift, hop)
  InitialStateSpec initial;
};

struct PerturbationSpec {
  bool actuator_noise = false;   // command *= f_a, f_a ~ N(1, noise_std) once per step
  double noise_std = 0.3;        // unitless
  bool time_delay = false;       // period becomes dt + D, D ~ U(0, max_delay_s)
  double max_delay_s = 0.5;      // s
  int blur_level = 0;            // 0 (off) .. 4; observation = mean of last level+1 frames
};

// How the camera model sets its gain: a fixed value, or a first-order loop towards a target
// mean level (auto-exposure).
enum class ExposureMode { Fixed, Auto };

// $.lighting.eclipse.model: where the sun goes off. `schedule`: between two episode times;
// `cylindrical` / `conical`: inside the Earth's shadow at the reference orbit's position
// (needs `lighting.from_orbit`, docs/orbit.md "Lighting from the orbit").
enum class EclipseModel { Schedule, Cylindrical, Conical };

// $.sensors.camera: exposure, full well, blooming, shot and read noise, applied to the
// rendered (and blurred) colour at read-out (engine/sensors/camera_model.h).
struct CameraSensorSpec {
  bool enabled = false;                    // apply the model (`--perturb camera_noise` sets it)
  ExposureMode exposure = ExposureMode::Fixed;
  double gain = 1.0;                       // unitless, signal = gain x rendered level; auto: the gain at reset
  double target_level = 110;               // levels (0..255), auto: mean level the loop drives towards
  double time_constant_s = 0.5;            // s, auto: first-order time constant of the gain
  double min_gain = 0.0625;                // unitless, auto: lower bound of the gain
  double max_gain = 16;                    // unitless, auto: upper bound of the gain
  double saturation_level = 255;           // levels, full well: charge above it clips and may bloom
  double bloom_fraction = 0.5;             // unitless, share of the charge above saturation that spills along the column
  bool shot_noise = true;                  // Poisson photo-electron noise (normal approximation)
  double electrons_per_level = 20;         // e-/level, photo-electron scale: shot variance = level / this, in levels^2
  double read_noise_levels = 2.0;          // levels, sigma of the read-out noise
};

// $.sensors.depth: range noise, dropouts and a maximum range, applied to the observation's
// depth (engine/sensors/depth_model.h). A dropped pixel reads 0, the render's "no return".
struct DepthSensorSpec {
  bool enabled = false;                    // apply the model (`--perturb depth_model` sets it)
  double noise_floor_m = 0.001;            // m, sigma0 of sigma(z) = sigma0 + k z^2
  double noise_k_per_m = 0.0015;           // 1/m, k of sigma(z); sigma at 1 m = sigma0 + k
  double min_brightness = 8;               // levels, mean RGB of the render below this: no return
  double max_incidence_deg = 75;           // deg, angle between the ray and the surface normal above this: no return
  double max_range_m = 15;                 // m, depth beyond this: no return
};

// $.sensors.randomise: per-episode uniform draws for training, from the sensor stream at reset.
struct SensorRandomiseSpec {
  bool enabled = false;                    // draw the four values below at each reset
  double gain_min = 0.7;                   // unitless, exposure gain (auto: the gain at reset)
  double gain_max = 1.4;                   // unitless
  double read_noise_min_levels = 0.5;      // levels, read-noise sigma
  double read_noise_max_levels = 4.0;      // levels
  double electrons_per_level_min = 5;      // e-/level, shot-noise scale
  double electrons_per_level_max = 50;     // e-/level
  double depth_k_min_per_m = 0.0005;       // 1/m, k of the depth noise
  double depth_k_max_per_m = 0.005;        // 1/m
};

// $.sensors: the camera and depth sensor models; without the block (or with both off) the
// observation is the render itself.
struct SensorsSpec {
  CameraSensorSpec camera;
  DepthSensorSpec depth;
  SensorRandomiseSpec randomise;
};

struct EpisodeSpec {
  double control_period_s = 0.1;               // s, one camera frame per control step
  int substeps = 10;                           // physics substeps per control period
  Eigen::Vector3d r_star_m{0.0, 0.0, 5.0};     // m, desired target position in C
  double lambda = 1.0;                         // 1/m, weight of the distance error
  double in_view_reward = 1.0;                 // reward per step while in view
  double out_of_view_reward = -5.0;            // reward per step while out of view
  double lost_distance_m = 15.0;               // m, e above this counts as lost
  int patience_steps = 20;                     // W: terminate when lost count exceeds it
  int max_steps = 1000;                        // truncate after this many steps
  double fuel_weight = 0.0;                    // 1/(m/s), reward term -fuel_weight * |delta-v of the step|
};

// The reference orbit and relative dynamics (docs/orbit.md). I is the LVLH frame L of the
// reference point, rotated so the chaser's camera looks along the boresight; the chaser
// starts at its origin.
struct OrbitSpec {
  OrbitModel model = OrbitModel::Free;
  bool j2 = false;                       // two_body: add the Earth's J2 to every body
  double altitude_km = 500.0;            // km, reference semi-major axis above R_E (when semi_major_axis_km is 0)
  double semi_major_axis_km = 0.0;       // km, reference semi-major axis; 0: R_E + altitude_km
  double eccentricity = 0.0;             // unitless, two_body only (hcw needs 0)
  double inclination_deg = 51.6;         // deg
  double raan_deg = 0.0;                 // deg, right ascension of the ascending node
  double argument_of_perigee_deg = 0.0;  // deg, eccentric orbits only
  double argument_of_latitude_deg = 0.0; // deg, of the reference point at t = 0
  Boresight boresight = Boresight::VBar;
  // The sun for `lighting.from_orbit`: a direction in E, or a date for the solar ephemeris.
  Eigen::Vector3d sun_direction_E{0.0, 0.0, 0.0};  // unit, the sunlight's travel direction in E; zero: from `date`
  std::string date;                      // UTC ISO 8601 date (and time) at t = 0; "": use sun_direction_E
};

// $.lighting.earth: the Earth below the orbit, as a second (diffuse, bluish) light.
struct EarthSpec {
  bool visible = false;                    // the Earth is in the sky (its albedo light; its disc is drawn behind)
  double altitude_km = 500.0;              // km, the chaser's altitude above the Earth's surface
  Eigen::Vector3d nadir_I{0.0, 1.0, 0.0};  // unit, from the chaser towards the Earth's centre, in I
  double albedo = 0.3;                     // unitless Bond albedo of the Earth
};

// $.lighting.eclipse: a scheduled pass through the Earth's shadow (off when end_s <= start_s).
struct EclipseSpec {
  EclipseModel model = EclipseModel::Schedule;
  double start_s = 0.0;     // s of episode time, the sun is fully off from here
  double end_s = 0.0;       // s, to here
  double penumbra_s = 0.0;  // s, linear ramp of the sun 1 -> 0 before start_s and 0 -> 1 after end_s
};

// $.lighting: the sun, the Earth and eclipses (issue 29). Absent: the paper's fixed sun and
// shader, bit for bit.
struct LightingSpec {
  Eigen::Vector3d sun_direction_I{0.0, 0.0, 0.0};  // unit, the sunlight's travel direction in I; zero: use the angles
  double sun_azimuth_deg = -24.0;    // deg, sun seen from the target, from the line of sight (0: behind the camera)
  double sun_elevation_deg = 17.0;   // deg, towards the image's top
  double irradiance = 1.0;           // unitless, 1 = 1361 W/m^2 at 1 AU
  double ambient = 0.02;             // unitless, starlight share of a surface's colour
  bool specular = true;              // Blinn-Phong highlights from the materials' Ks/Ns
  bool shadows = true;               // shadow map from the sun (targets and the chaser's box cast)
  bool stars = false;                // a star field fixed in I behind everything
  bool from_orbit = false;           // the sun, the Earth's direction and altitude follow the `orbit` block
  EarthSpec earth;
  EclipseSpec eclipse;
};

// $.randomisation.lighting: drawn once per episode from the episode seed, on its own stream.
struct LightingRandomisationSpec {
  double sun_azimuth_min_deg = -180.0;   // deg, azimuth ~ U(min, max) from the line of sight
  double sun_azimuth_max_deg = 180.0;    // deg
  double sun_elevation_min_deg = -60.0;  // deg, elevation ~ U(min, max)
  double sun_elevation_max_deg = 60.0;   // deg
  double irradiance_min = 1.0;           // unitless, irradiance ~ U(min, max)
  double irradiance_max = 1.0;           // unitless
  double earth_visible_probability = 0.0;  // unitless, P(the Earth is in the sky)
};

// $.randomisation: domain randomisation for training, one optional object per subsystem.
struct RandomisationSpec {
  std::optional<LightingRandomisationSpec> lighting;  // implies a default `lighting` block when that is absent
  bool empty() const { return !lighting; }
};

struct SceneSpec {
  std::string name = "unnamed";
  std::uint64_t seed = 0;             // default episode seed
  ChaserSpec chaser;
  CameraSpec camera;
  std::vector<TargetSpec> targets;    // the first one is the tracked target
  PerturbationSpec perturbations;
  SensorsSpec sensors;                // camera and depth sensor models (off by default)
  EpisodeSpec episode;
  OrbitSpec orbit;                    // optional block; model free without it
  MeshImportLimits mesh_import;       // bounds of the child process that imports user meshes
  std::optional<LightingSpec> lighting;  // absent: the paper's sky (images as before issue 29)
  RandomisationSpec randomisation;       // written only when it holds a section
  std::filesystem::path source_file;  // the scene file it was loaded from; names it in errors (not saved)
};

const char* to_string(ActuatorMode mode);
const char* to_string(MotionPreset preset);
const char* to_string(ActionSpace space);
const char* to_string(OrbitModel model);
const char* to_string(Boresight boresight);
const char* to_string(EclipseModel model);
const char* to_string(AttitudeMode mode);

}  // namespace avt
