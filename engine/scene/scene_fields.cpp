#include "engine/scene/scene_fields.h"

#include <array>
#include <cmath>

#include "engine/io/utc_date.h"

namespace avt {

namespace {

// Generous physical bounds: wide enough for any study, tight enough to catch typos.
constexpr double kMaxCoordinateM = 1000.0;
constexpr double kMaxSpeedMps = 100.0;
constexpr double kMaxSpinDegps = 360.0;

using Top = SceneSpec;
using Chaser = ChaserSpec;
using Camera = CameraSpec;
using Target = TargetSpec;
using Initial = InitialStateSpec;
using Perturb = PerturbationSpec;
using Episode = EpisodeSpec;
using CameraSensor = CameraSensorSpec;
using DepthSensor = DepthSensorSpec;
using Randomise = SensorRandomiseSpec;
using Mesh = MeshImportLimits;
using Light = LightingSpec;
using Earth = EarthSpec;
using Eclipse = EclipseSpec;
using LightRandom = LightingRandomisationSpec;

constexpr double kMaxEpisodeS = 1e6;

// A unit vector within 1e-3 (a direction typed by hand to 3-4 digits passes).
bool is_unit(const Eigen::Vector3d& v) { return std::abs(v.norm() - 1.0) <= 1e-3; }
using Orbit = OrbitSpec;

// $: the scene's label and default seed (the nested objects follow in scene_json.cpp).
constexpr std::array<SpecField<Top>, 2> kTop = {{
    {.key = "name", .member = &Top::name, .unit = "",
     .help = "label shown in progress lines and reports"},
    {.key = "seed", .member = &Top::seed, .unit = "",
     .help = "default episode seed; `avt run --seed N` overrides it. Same scene + same seed: identical trajectory"},
}};

// $.chaser: the free-floating box that carries the camera (paper §II-A).
constexpr std::array<SpecField<Chaser>, 14> kChaser = {{
    {.key = "mass_kg", .member = &Chaser::mass_kg, .unit = "kg", .min = 1.0, .max = 1e5,
     .help = "chaser mass", .step = 0.5},
    {.key = "actuator", .member = &Chaser::actuator, .unit = "",
     .help = "actuator mode, see below"},
    {.key = "action_space", .member = &Chaser::action_space, .unit = "",
     .help = "what an action is: one of the 11 discrete actions, or a point of [-1, 1]^3, see below"},
    {.key = "max_force_n", .member = &Chaser::max_force_n, .unit = "N", .min = 0.0, .max = 1e4,
     .help = "force mode: force of one action unit, and the per-axis bound |u|inf", .step = 0.5},
    {.key = "max_speed_mps", .member = &Chaser::max_speed_mps, .unit = "m/s", .min = 0.0, .max = kMaxSpeedMps,
     .help = "velocity mode: speed of one action unit, and the per-axis bound", .step = 0.05},
    {.key = "position_step_m", .member = &Chaser::position_step_m, .unit = "m", .min = 0.0, .max = 10.0,
     .help = "position mode: distance moved per action unit per control step", .step = 0.01},
    {.key = "size_m", .member = &Chaser::size_m, .unit = "m", .min = 0.05, .max = 20.0,
     .help = "collision-box edges along x, y, z of B. `size_m[2] / 2` also places the camera (front face)",
     .step = 0.01},
    {.key = "isp_s", .member = &Chaser::isp_s, .unit = "s", .min = 1.0, .max = 1e5,
     .help = "specific impulse: the propellant an episode's delta-v costs, by the rocket equation from mass_kg "
             "(220 s: a hydrazine monopropellant thruster)",
     .step = 1.0},
    {.key = "attitude", .member = &Chaser::attitude, .unit = "",
     .help = "`fixed`: B (and the camera C) stays aligned with I, the paper's chaser. `controlled`: reaction wheels "
             "turn B towards each step's pointing command, under the torque and rate bounds below (see "
             "[docs/orbit.md](orbit.md#pointing))"},
    {.key = "max_wheel_torque_nm", .member = &Chaser::max_wheel_torque_nm, .unit = "N m", .min = 1e-6, .max = 1e4,
     .help = "controlled: bound of each axis of the wheels' torque on B", .step = 0.01},
    {.key = "max_body_rate_degps", .member = &Chaser::max_body_rate_degps, .unit = "deg/s", .min = 1e-3,
     .max = kMaxSpinDegps, .help = "controlled: bound of the body rate |w| the controller commands", .step = 0.1},
    {.key = "attitude_bandwidth_radps", .member = &Chaser::attitude_bandwidth_radps, .unit = "rad/s", .min = 1e-3,
     .max = 100.0, .help = "controlled: natural frequency w_n of the PD attitude loop (unsaturated)", .step = 0.01},
    {.key = "attitude_damping", .member = &Chaser::attitude_damping, .unit = "", .min = 0.1, .max = 10.0,
     .help = "controlled: damping ratio zeta of the attitude loop (1: critically damped)", .step = 0.01},
    {.key = "inertia_kgm2", .member = &Chaser::inertia_kgm2, .unit = "kg m^2", .min = 0.0, .max = 1e7,
     .help = "controlled: principal moments of inertia about x, y, z of B; `[0, 0, 0]`: the solid box of "
             "`mass_kg` and `size_m`, `m (b^2 + c^2) / 12`",
     .step = 0.1},
}};

// $.camera: the chaser's RGB-D camera (paper Eq. 4).
constexpr std::array<SpecField<Camera>, 7> kCamera = {{
    {.key = "width_px", .member = &Camera::width_px, .unit = "px", .min = 16, .max = 4096,
     .help = "image width W", .step = 1},
    {.key = "height_px", .member = &Camera::height_px, .unit = "px", .min = 16, .max = 4096,
     .help = "image height H", .step = 1},
    {.key = "fov_x_deg", .member = &Camera::fov_x_deg, .unit = "deg", .min = 1.0, .max = 170.0,
     .help = "horizontal field of view alpha_x", .step = 0.2},
    {.key = "fov_y_deg", .member = &Camera::fov_y_deg, .unit = "deg", .min = 1.0, .max = 170.0,
     .help = "vertical field of view alpha_y", .step = 0.2},
    {.key = "near_m", .member = &Camera::near_m, .unit = "m", .min = 0.001, .max = 100.0,
     .help = "near clip plane", .step = 0.01},
    {.key = "far_m", .member = &Camera::far_m, .unit = "m", .min = 0.01, .max = 10000.0,
     .help = "far clip plane; depth is 0 where nothing lies within it", .step = 0.1},
    {.key = "supersample", .member = &Camera::supersample, .unit = "", .min = 1, .max = 8,
     .help = "renders `supersample` x W by `supersample` x H and area-averages colour and depth down to W x H "
             "(the id mask takes each block's centre sample): `64` px with `4` equals a `256` px render "
             "resized by `cv::resize(INTER_AREA)`. 1 renders W x H directly",
     .step = 1},
}};

// $.targets[i]: one rigid target with no control force (its "initial" object follows).
constexpr std::array<SpecField<Target>, 8> kTarget = {{
    {.key = "model", .member = &Target::model, .unit = "",
     .help = "a library model (e.g. `\"satellite_03\"`), see [Meshes and the model library](#meshes-and-the-model-library)",
     .omit_empty = true},
    {.key = "mesh_path", .member = &Target::mesh_path, .unit = "",
     .help = "a user mesh assimp can read; a relative path resolves against the **scene file's folder**",
     .omit_empty = true},
    {.key = "scale", .member = &Target::scale, .unit = "", .min = 1e-3, .max = 1e3,
     .help = "multiplies the mesh vertex coordinates (mesh units x scale = metres)", .step = 0.01},
    {.key = "mass_kg", .member = &Target::mass_kg, .unit = "kg", .min = 1e-3, .max = 1e9,
     .help = "mass; the inertia follows from the scaled mesh at uniform density", .step = 1.0},
    {.key = "tumble", .member = &Target::tumble, .unit = "",
     .help = "`true`: torque-free rigid-body tumbling with the mesh's inertia (gyroscopic terms on). `false`: the "
             "angular velocity stays constant (paper Eq. 2)"},
    {.key = "motion", .member = &Target::motion, .unit = "",
     .help = "motion preset, see [Motion presets](#motion-presets)"},
    {.key = "motion_speed_mps", .member = &Target::motion_speed_mps, .unit = "m/s", .min = 0.0, .max = kMaxSpeedMps,
     .help = "speed of the six translating presets", .step = 0.01},
    {.key = "motion_size_m", .member = &Target::motion_size_m, .unit = "m", .min = 0.0, .max = kMaxCoordinateM,
     .help = "size of the orbital presets: the ellipse's radial semi-axis, the drift's radial offset, the hop's "
             "length, the random orbit's largest semi-axis (see [Motion presets](#motion-presets))",
     .step = 0.01},
}};

// $.targets[i].initial: a fixed start (random = false) or the paper's distribution.
constexpr std::array<SpecField<Initial>, 10> kInitial = {{
    {.key = "random", .member = &Initial::random, .unit = "",
     .help = "draw the state (true) or use the fixed values (false)"},
    {.key = "p_C_T_m", .member = &Initial::p_C_T_m, .unit = "m", .min = -kMaxCoordinateM, .max = kMaxCoordinateM,
     .help = "fixed: position of the centre of mass in C at reset", .step = 0.02},
    {.key = "v_C_T_mps", .member = &Initial::v_C_T_mps, .unit = "m/s", .min = -kMaxSpeedMps, .max = kMaxSpeedMps,
     .help = "fixed: linear velocity, C axes (the chaser is at rest, so this is also the inertial velocity)",
     .step = 0.005},
    {.key = "attitude_deg", .member = &Initial::attitude_deg, .unit = "deg", .min = -360.0, .max = 360.0,
     .help = "fixed: roll, pitch, yaw of T in C (see [Frames](#frames))", .step = 0.5},
    {.key = "w_T_degps", .member = &Initial::w_T_degps, .unit = "deg/s", .min = -kMaxSpinDegps, .max = kMaxSpinDegps,
     .help = "fixed: angular velocity at reset, in T axes", .step = 0.1},
    {.key = "position_std_xy_m", .member = &Initial::position_std_xy_m, .unit = "m", .min = 0.0, .max = 100.0,
     .help = "random: standard deviation of x and y in C", .step = 0.01},
    {.key = "depth_min_m", .member = &Initial::depth_min_m, .unit = "m", .min = 0.0, .max = kMaxCoordinateM,
     .help = "random: lower bound of z (uniform)", .step = 0.05},
    {.key = "depth_max_m", .member = &Initial::depth_max_m, .unit = "m", .min = 0.0, .max = kMaxCoordinateM,
     .help = "random: upper bound of z (uniform)", .step = 0.05},
    {.key = "velocity_std_mps", .member = &Initial::velocity_std_mps, .unit = "m/s", .min = 0.0, .max = 10.0,
     .help = "random: standard deviation of each linear-velocity component", .step = 0.01},
    {.key = "max_spin_degps", .member = &Initial::max_spin_degps, .unit = "deg/s", .min = 0.0, .max = kMaxSpinDegps,
     .help = "random: bound of each angular-velocity component", .step = 0.1},
}};

// $.perturbations: paper §II-B, each drawn from the episode's generator once per step.
constexpr std::array<SpecField<Perturb>, 5> kPerturb = {{
    {.key = "actuator_noise", .member = &Perturb::actuator_noise, .unit = "",
     .help = "multiply the (saturated) command by `f_a ~ N(1, noise_std)`, one draw per step. `f_a` is not "
             "clipped, so the command may exceed its bound or, rarely, reverse"},
    {.key = "noise_std", .member = &Perturb::noise_std, .unit = "", .min = 0.0, .max = 2.0,
     .help = "standard deviation of `f_a`", .step = 0.01},
    {.key = "time_delay", .member = &Perturb::time_delay, .unit = "",
     .help = "the step lasts `control_period_s + D`, `D ~ U(0, max_delay_s)`, under the same (stale) command; "
             "the step's `time_s` advances by the longer duration"},
    {.key = "max_delay_s", .member = &Perturb::max_delay_s, .unit = "s", .min = 0.0, .max = 5.0,
     .help = "upper bound of D", .step = 0.01},
    {.key = "blur_level", .member = &Perturb::blur_level, .unit = "", .min = 0, .max = 4,
     .help = "0 off; level L >= 1: the RGB and depth observations are the mean of the last L + 1 rendered frames "
             "(at reset the history is filled with the first frame)"},
}};

// $.sensors.camera: the camera model, applied at read-out after the blur (exposure integration).
constexpr std::array<SpecField<CameraSensor>, 12> kCameraSensor = {{
    {.key = "enabled", .member = &CameraSensor::enabled, .unit = "",
     .help = "apply the camera model to the observation's colour; `--perturb camera_noise` turns it on with "
             "this block's values. Its draws come from the episode's sensor stream, never the actuator's"},
    {.key = "exposure", .member = &CameraSensor::exposure, .unit = "",
     .help = "`fixed`: signal = `gain` x rendered level. `auto`: each frame the gain moves towards "
             "`target_level / mean rendered level` by `1 - exp(-dt / time_constant_s)` (first order, starting "
             "from `gain` at reset)"},
    {.key = "gain", .member = &CameraSensor::gain, .unit = "", .min = 0.0, .max = 64.0,
     .help = "exposure gain (fixed), or the gain at reset (auto)", .step = 0.01},
    {.key = "target_level", .member = &CameraSensor::target_level, .unit = "levels", .min = 1.0, .max = 255.0,
     .help = "auto: the mean image level (before noise and clipping) the gain converges to", .step = 0.5},
    {.key = "time_constant_s", .member = &CameraSensor::time_constant_s, .unit = "s", .min = 0.001, .max = 100.0,
     .help = "auto: time constant of the gain loop; 63 % of a step in brightness is corrected after it",
     .step = 0.01},
    {.key = "min_gain", .member = &CameraSensor::min_gain, .unit = "", .min = 0.0, .max = 64.0,
     .help = "auto: lower bound of the gain", .step = 0.01},
    {.key = "max_gain", .member = &CameraSensor::max_gain, .unit = "", .min = 0.0, .max = 64.0,
     .help = "auto: upper bound of the gain (a black frame leaves the gain where it is)", .step = 0.01},
    {.key = "saturation_level", .member = &CameraSensor::saturation_level, .unit = "levels", .min = 1.0,
     .max = 255.0, .help = "full well: a pixel's signal clips here (255: the 8-bit top)", .step = 0.5},
    {.key = "bloom_fraction", .member = &CameraSensor::bloom_fraction, .unit = "", .min = 0.0, .max = 1.0,
     .help = "share of the charge above saturation that spills into the same column, half up and half down, "
             "filling each neighbour to saturation before passing on (CCD-style blooming; 0: none)",
     .step = 0.01},
    {.key = "shot_noise", .member = &CameraSensor::shot_noise, .unit = "",
     .help = "photon shot noise: a level s reads `s + sqrt(s / electrons_per_level) N(0, 1)` (Poisson's normal "
             "approximation)"},
    {.key = "electrons_per_level", .member = &CameraSensor::electrons_per_level, .unit = "e-/level", .min = 0.01,
     .max = 1e6, .help = "photo-electron scale: the shot-noise variance at level s is `s / electrons_per_level` "
                         "levels^2 (full well = saturation_level x this)",
     .step = 0.1},
    {.key = "read_noise_levels", .member = &CameraSensor::read_noise_levels, .unit = "levels", .min = 0.0,
     .max = 64.0, .help = "sigma of the read-out noise, added with the shot noise before clipping and rounding "
                          "to 8 bits",
     .step = 0.01},
}};

// $.sensors.depth: the depth model, applied to the observation's depth after the blur.
constexpr std::array<SpecField<DepthSensor>, 6> kDepthSensor = {{
    {.key = "enabled", .member = &DepthSensor::enabled, .unit = "",
     .help = "apply the depth model; `--perturb depth_model` turns it on with this block's values. Dropped pixels "
             "read 0, the render's own \"no return\""},
    {.key = "noise_floor_m", .member = &DepthSensor::noise_floor_m, .unit = "m", .min = 0.0, .max = 10.0,
     .help = "sigma0: a pixel at depth z reads `z + (sigma0 + k z^2) N(0, 1)`", .step = 0.0005},
    {.key = "noise_k_per_m", .member = &DepthSensor::noise_k_per_m, .unit = "1/m", .min = 0.0, .max = 1.0,
     .help = "k of the range noise; the sigma at 1 m is `sigma0 + k`", .step = 0.0001},
    {.key = "min_brightness", .member = &DepthSensor::min_brightness, .unit = "levels", .min = 0.0, .max = 255.0,
     .help = "a pixel whose rendered colour (mean of R, G, B, before the camera model) is darker than this reads "
             "0",
     .step = 0.5},
    {.key = "max_incidence_deg", .member = &DepthSensor::max_incidence_deg, .unit = "deg", .min = 0.0, .max = 90.0,
     .help = "a pixel whose surface (normal from the depth image's neighbours) meets its ray at more than this "
             "angle from the normal reads 0 (grazing incidence)",
     .step = 0.5},
    {.key = "max_range_m", .member = &DepthSensor::max_range_m, .unit = "m", .min = 0.01, .max = 10000.0,
     .help = "a pixel deeper than this reads 0", .step = 0.1},
}};

// $.sensors.randomise: domain randomisation of the sensors for training, drawn at each reset.
constexpr std::array<SpecField<Randomise>, 9> kRandomise = {{
    {.key = "enabled", .member = &Randomise::enabled, .unit = "",
     .help = "at each reset draw the exposure gain, read noise, shot-noise scale and depth k uniformly from the "
             "ranges below (from the episode's sensor stream), in place of the camera and depth blocks' values"},
    {.key = "gain_min", .member = &Randomise::gain_min, .unit = "", .min = 0.0, .max = 64.0,
     .help = "lower bound of the exposure gain", .step = 0.01},
    {.key = "gain_max", .member = &Randomise::gain_max, .unit = "", .min = 0.0, .max = 64.0,
     .help = "upper bound of the exposure gain", .step = 0.01},
    {.key = "read_noise_min_levels", .member = &Randomise::read_noise_min_levels, .unit = "levels", .min = 0.0,
     .max = 64.0, .help = "lower bound of the read-noise sigma", .step = 0.01},
    {.key = "read_noise_max_levels", .member = &Randomise::read_noise_max_levels, .unit = "levels", .min = 0.0,
     .max = 64.0, .help = "upper bound of the read-noise sigma", .step = 0.01},
    {.key = "electrons_per_level_min", .member = &Randomise::electrons_per_level_min, .unit = "e-/level",
     .min = 0.01, .max = 1e6, .help = "lower bound of the shot-noise scale", .step = 0.1},
    {.key = "electrons_per_level_max", .member = &Randomise::electrons_per_level_max, .unit = "e-/level",
     .min = 0.01, .max = 1e6, .help = "upper bound of the shot-noise scale", .step = 0.1},
    {.key = "depth_k_min_per_m", .member = &Randomise::depth_k_min_per_m, .unit = "1/m", .min = 0.0, .max = 1.0,
     .help = "lower bound of the depth noise's k", .step = 0.0001},
    {.key = "depth_k_max_per_m", .member = &Randomise::depth_k_max_per_m, .unit = "1/m", .min = 0.0, .max = 1.0,
     .help = "upper bound of the depth noise's k", .step = 0.0001},
}};

// $.episode: paper §II-C, the reward and the delayed ending.
constexpr std::array<SpecField<Episode>, 10> kEpisode = {{
    {.key = "control_period_s", .member = &Episode::control_period_s, .unit = "s", .min = 0.001, .max = 10.0,
     .help = "dt: one agent decision and one camera frame per period", .step = 0.001},
    {.key = "substeps", .member = &Episode::substeps, .unit = "", .min = 1, .max = 1000,
     .help = "physics substeps per period (substep `h = control_period_s / substeps`; a delayed step runs extra "
             "substeps of h, the last one shortened)",
     .step = 0.2},
    {.key = "r_star_m", .member = &Episode::r_star_m, .unit = "m", .min = -kMaxCoordinateM, .max = kMaxCoordinateM,
     .help = "r*, the desired target position in C", .step = 0.05},
    {.key = "lambda", .member = &Episode::lambda, .unit = "1/m", .min = 0.0, .max = 100.0,
     .help = "lambda, weight of the distance error in the reward", .step = 0.01},
    {.key = "in_view_reward", .member = &Episode::in_view_reward, .unit = "", .min = -1e3, .max = 1e3,
     .help = "r_vis while the target is in view", .step = 0.1},
    {.key = "out_of_view_reward", .member = &Episode::out_of_view_reward, .unit = "", .min = -1e3, .max = 1e3,
     .help = "r_vis while it is not", .step = 0.1},
    {.key = "lost_distance_m", .member = &Episode::lost_distance_m, .unit = "m", .min = 0.0, .max = kMaxCoordinateM,
     .help = "e above this counts as lost", .step = 0.1},
    {.key = "patience_steps", .member = &Episode::patience_steps, .unit = "steps", .min = 10, .max = 20,
     .help = "W of the delayed ending", .step = 0.1},
    {.key = "max_steps", .member = &Episode::max_steps, .unit = "steps", .min = 1, .max = 1000000,
     .help = "the episode is truncated after this many steps", .step = 5.0},
    {.key = "fuel_weight", .member = &Episode::fuel_weight, .unit = "s/m", .min = 0.0, .max = 1e4,
     .help = "fuel term of the reward: `- fuel_weight * |delta-v of the step|` (m/s); 0 leaves the reward as it was",
     .step = 0.01},
}};

// $.orbit: the reference orbit and the relative dynamics (docs/orbit.md).
constexpr std::array<SpecField<Orbit>, 12> kOrbit = {{
    {.key = "model", .member = &Orbit::model, .unit = "",
     .help = "`free`: free-floating (the paper); `hcw`: Hill-Clohessy-Wiltshire about a circular reference orbit; "
             "`two_body`: every body in the Earth's point-mass field (+ J2), seen in the reference LVLH frame"},
    {.key = "j2", .member = &Orbit::j2, .unit = "", .help = "two_body: add the Earth's J2 to every body"},
    {.key = "altitude_km", .member = &Orbit::altitude_km, .unit = "km", .min = 100.0, .max = 1e6,
     .help = "reference semi-major axis above the equatorial radius (used when semi_major_axis_km is 0)", .step = 1.0},
    {.key = "semi_major_axis_km", .member = &Orbit::semi_major_axis_km, .unit = "km", .min = 0.0, .max = 1e6,
     .help = "reference semi-major axis; 0: R_E + altitude_km", .step = 1.0},
    {.key = "eccentricity", .member = &Orbit::eccentricity, .unit = "", .min = 0.0, .max = 0.9,
     .help = "reference eccentricity (two_body; hcw needs 0)", .step = 0.001},
    {.key = "inclination_deg", .member = &Orbit::inclination_deg, .unit = "deg", .min = 0.0, .max = 180.0,
     .help = "reference inclination", .step = 0.1},
    {.key = "raan_deg", .member = &Orbit::raan_deg, .unit = "deg", .min = -360.0, .max = 360.0,
     .help = "right ascension of the ascending node", .step = 0.1},
    {.key = "argument_of_perigee_deg", .member = &Orbit::argument_of_perigee_deg, .unit = "deg", .min = -360.0,
     .max = 360.0, .help = "argument of perigee (eccentric orbits)", .step = 0.1},
    {.key = "argument_of_latitude_deg", .member = &Orbit::argument_of_latitude_deg, .unit = "deg", .min = -360.0,
     .max = 360.0, .help = "argument of latitude of the reference point at t = 0", .step = 0.1},
    {.key = "boresight", .member = &Orbit::boresight, .unit = "",
     .help = "the LVLH axis the camera (z of I) looks along: `v_bar` (direction of flight, image down towards the "
             "Earth) or `r_bar` (radially up)"},
    {.key = "sun_direction_E", .member = &Orbit::sun_direction_E, .unit = "", .min = -1.0, .max = 1.0,
     .help = "for `lighting.from_orbit`: unit direction the sunlight travels (from the sun to the Earth) in the "
             "Earth-centred inertial frame E (x: the equinox, z: the Earth's axis), fixed; `[0, 0, 0]`: from `date`",
     .step = 0.01},
    {.key = "date", .member = &Orbit::date, .unit = "",
     .help = "for `lighting.from_orbit` without `sun_direction_E`: the UTC date (ISO 8601, `2026-03-20` or "
             "`2026-03-20T12:00:00Z`) at t = 0, for the solar ephemeris (the Astronomical Almanac's, 0.01 deg) and "
             "the Earth's turn (sidereal time)",
     .omit_empty = true},
}};

// $.mesh_import: bounds of the child process that imports mesh_path files.
constexpr std::array<SpecField<Mesh>, 3> kMesh = {{
    {.key = "memory_mb", .member = &Mesh::memory_mb, .unit = "MB", .min = 16.0, .max = 1e6,
     .help = "memory the importer may grow by; `AVT_MESH_MEMORY_MB` overrides the scene", .step = 16.0},
    {.key = "time_s", .member = &Mesh::time_s, .unit = "s", .min = 0.1, .max = 3600.0,
     .help = "CPU time and wall time of one import; `AVT_MESH_TIME_S` overrides the scene", .step = 0.1},
    {.key = "output_mb", .member = &Mesh::output_mb, .unit = "MB", .min = 1.0, .max = 1e6,
     .help = "size of the arrays it may send back; `AVT_MESH_OUTPUT_MB` overrides the scene", .step = 16.0},
}};

// $.lighting: the sun of issue 29 (the Earth and eclipse objects follow in scene_json.cpp).
constexpr std::array<SpecField<Light>, 9> kLight = {{
    {.key = "sun_direction_I", .member = &Light::sun_direction_I, .unit = "", .min = -1.0, .max = 1.0,
     .help = "unit direction the sunlight travels (from the sun to the scene) in I, fixed for the episode; "
             "`[0, 0, 0]`: place the sun by `sun_azimuth_deg` and `sun_elevation_deg` instead",
     .step = 0.01},
    {.key = "sun_azimuth_deg", .member = &Light::sun_azimuth_deg, .unit = "deg", .min = -360.0, .max = 360.0,
     .help = "where the sun stands seen from the tracked target, about the chaser->target line of sight at "
             "reset: 0 straight behind the camera (front-lit), +90 towards the image's right (+x of C), 180 "
             "behind the target (back-lit). Fixed in I for the episode",
     .step = 0.5},
    {.key = "sun_elevation_deg", .member = &Light::sun_elevation_deg, .unit = "deg", .min = -90.0, .max = 90.0,
     .help = "the sun's angle above the plane of the line of sight and the image's x axis, positive towards the "
             "image's top (-y of C)",
     .step = 0.5},
    {.key = "irradiance", .member = &Light::irradiance, .unit = "", .min = 0.0, .max = 100.0,
     .help = "scale of the sunlight (exposure): 1.0 = 1361 W/m^2, the solar constant at 1 AU", .step = 0.01},
    {.key = "ambient", .member = &Light::ambient, .unit = "", .min = 0.0, .max = 1.0,
     .help = "starlight: the share of a surface's colour seen with no sun and no Earth", .step = 0.005},
    {.key = "specular", .member = &Light::specular, .unit = "",
     .help = "Blinn-Phong highlights from the materials' `Ks` and `Ns` (glTF: metallic and roughness)"},
    {.key = "shadows", .member = &Light::shadows, .unit = "",
     .help = "shadow map from the sun: every target shadows itself and the others, and the chaser's box "
             "(`chaser.size_m`) casts onto them (it is never drawn in the camera image)"},
    {.key = "stars", .member = &Light::stars, .unit = "",
     .help = "a dim star field fixed in I behind the targets and the Earth (a camera exposed for a sunlit target "
             "would not see them: off by default)"},
    {.key = "from_orbit", .member = &Light::from_orbit, .unit = "",
     .help = "the sky of the `orbit` block (model `hcw` or `two_body`): each frame the sun of `orbit.sun_direction_E` "
             "or `orbit.date` as the reference point's LVLH frame sees it, the Earth at nadir at the orbit's "
             "altitude (the sun's angles, `earth.nadir_I` and `earth.altitude_km` are not read; the stars stay "
             "fixed in E), and with `eclipse.model` `cylindrical` or `conical` the Earth's shadow (docs/orbit.md)"},
}};

// $.lighting.earth: the Earth's albedo light (its disc in the image is the background pass).
constexpr std::array<SpecField<Earth>, 4> kEarth = {{
    {.key = "visible", .member = &Earth::visible, .unit = "",
     .help = "the Earth is in the sky: a second, diffuse, bluish light from `nadir_I`, scaled by `albedo`, the "
             "view factor `(R / (R + h))^2` and the lit fraction `(1 + cos alpha) / 2` of its visible disc "
             "(alpha: the sun-Earth-chaser phase angle)"},
    {.key = "altitude_km", .member = &Earth::altitude_km, .unit = "km", .min = 100.0, .max = 100000.0,
     .help = "h, the chaser's altitude above the surface (R = 6378.137 km)", .step = 1.0},
    {.key = "nadir_I", .member = &Earth::nadir_I, .unit = "", .min = -1.0, .max = 1.0,
     .help = "unit direction from the chaser to the Earth's centre, in I", .step = 0.01},
    {.key = "albedo", .member = &Earth::albedo, .unit = "", .min = 0.0, .max = 1.0,
     .help = "the Earth's Bond albedo", .step = 0.01},
}};

// $.lighting.eclipse: the sun off between two episode times.
constexpr std::array<SpecField<Eclipse>, 4> kEclipse = {{
    {.key = "model", .member = &Eclipse::model, .unit = "",
     .help = "`schedule`: the sun off between `start_s` and `end_s`; `cylindrical`: off in the Earth's cylindrical "
             "shadow; `conical`: the sun's disc (0.2666 deg) hidden by the Earth's, umbra and penumbra. The shadow "
             "models need `lighting.from_orbit` and do not read the times"},
    {.key = "start_s", .member = &Eclipse::start_s, .unit = "s", .min = 0.0, .max = kMaxEpisodeS,
     .help = "episode time at which the sun is fully off (the umbra begins)", .step = 0.1},
    {.key = "end_s", .member = &Eclipse::end_s, .unit = "s", .min = 0.0, .max = kMaxEpisodeS,
     .help = "episode time at which the umbra ends; `end_s == start_s`: no eclipse", .step = 0.1},
    {.key = "penumbra_s", .member = &Eclipse::penumbra_s, .unit = "s", .min = 0.0, .max = kMaxEpisodeS,
     .help = "length of the penumbra on each side: the sun ramps linearly 1 -> 0 over `[start_s - penumbra_s, "
             "start_s]` and 0 -> 1 over `[end_s, end_s + penumbra_s]`",
     .step = 0.1},
}};

// $.randomisation.lighting: per-episode ranges, drawn on a stream of their own.
constexpr std::array<SpecField<LightRandom>, 7> kLightRandom = {{
    {.key = "sun_azimuth_min_deg", .member = &LightRandom::sun_azimuth_min_deg, .unit = "deg", .min = -360.0,
     .max = 360.0, .help = "lower bound of the sun's azimuth (as `lighting.sun_azimuth_deg`), uniform", .step = 0.5},
    {.key = "sun_azimuth_max_deg", .member = &LightRandom::sun_azimuth_max_deg, .unit = "deg", .min = -360.0,
     .max = 360.0, .help = "upper bound of the azimuth", .step = 0.5},
    {.key = "sun_elevation_min_deg", .member = &LightRandom::sun_elevation_min_deg, .unit = "deg", .min = -90.0,
     .max = 90.0, .help = "lower bound of the sun's elevation (as `lighting.sun_elevation_deg`), uniform",
     .step = 0.5},
    {.key = "sun_elevation_max_deg", .member = &LightRandom::sun_elevation_max_deg, .unit = "deg", .min = -90.0,
     .max = 90.0, .help = "upper bound of the elevation", .step = 0.5},
    {.key = "irradiance_min", .member = &LightRandom::irradiance_min, .unit = "", .min = 0.0, .max = 100.0,
     .help = "lower bound of the irradiance scale, uniform", .step = 0.01},
    {.key = "irradiance_max", .member = &LightRandom::irradiance_max, .unit = "", .min = 0.0, .max = 100.0,
     .help = "upper bound of the irradiance scale", .step = 0.01},
    {.key = "earth_visible_probability", .member = &LightRandom::earth_visible_probability, .unit = "", .min = 0.0,
     .max = 1.0, .help = "probability that the Earth (and its albedo light) is in an episode's sky", .step = 0.01},
}};

// The rules across fields, each placed after the last field it reads.
constexpr int kMaxRenderPx = 8192;  // px, a rendered side (W or H times supersample): within GL's limits
constexpr std::array<SpecRule<Camera>, 2> kCameraRules = {{
    {"far_m", "far_m", "must be greater than near_m", [](const Camera& c) { return c.far_m > c.near_m; }},
    {"supersample", "supersample", "times width_px and times height_px must be at most 8192 px (the rendered size)",
     [](const Camera& c) {
       return static_cast<long>(c.width_px) * c.supersample <= kMaxRenderPx &&
              static_cast<long>(c.height_px) * c.supersample <= kMaxRenderPx;
     }},
}};
constexpr std::array<SpecRule<CameraSensor>, 1> kCameraSensorRules = {{
    {"max_gain", "max_gain", "must be >= min_gain", [](const CameraSensor& c) { return c.max_gain >= c.min_gain; }},
}};
constexpr std::array<SpecRule<Randomise>, 4> kRandomiseRules = {{
    {"gain_max", "gain_max", "must be >= gain_min", [](const Randomise& r) { return r.gain_max >= r.gain_min; }},
    {"read_noise_max_levels", "read_noise_max_levels", "must be >= read_noise_min_levels",
     [](const Randomise& r) { return r.read_noise_max_levels >= r.read_noise_min_levels; }},
    {"electrons_per_level_max", "electrons_per_level_max", "must be >= electrons_per_level_min",
     [](const Randomise& r) { return r.electrons_per_level_max >= r.electrons_per_level_min; }},
    {"depth_k_max_per_m", "depth_k_max_per_m", "must be >= depth_k_min_per_m",
     [](const Randomise& r) { return r.depth_k_max_per_m >= r.depth_k_min_per_m; }},
}};
constexpr std::array<SpecRule<Chaser>, 1> kChaserRules = {{
    {"inertia_kgm2", "inertia_kgm2", "must be [0, 0, 0] (the box's) or three positive moments",
     [](const Chaser& c) { return c.inertia_kgm2.isZero() || c.inertia_kgm2.minCoeff() > 0; }},
}};
constexpr std::array<SpecRule<Target>, 1> kTargetRules = {{
    {"mesh_path", "model", "give exactly one of \"model\" (a library name) or \"mesh_path\"",
     [](const Target& t) { return t.model.empty() != t.mesh_path.empty(); }},
}};
constexpr std::array<SpecRule<Orbit>, 3> kOrbitRules = {{
    {"boresight", "eccentricity", "must be 0 for model hcw (a circular reference orbit)",
     [](const Orbit& o) { return o.model != OrbitModel::Hcw || o.eccentricity == 0; }},
    {"sun_direction_E", "sun_direction_E", "must be a unit vector (norm 1 within 1e-3), or [0, 0, 0] to use date",
     [](const Orbit& o) { return o.sun_direction_E.squaredNorm() == 0 || is_unit(o.sun_direction_E); }},
    {"date", "date", "must be a UTC date in ISO 8601 form, YYYY-MM-DD or YYYY-MM-DDTHH:MM:SSZ",
     [](const Orbit& o) { return o.date.empty() || julian_date_utc(o.date).has_value(); }},
}};
constexpr std::array<SpecRule<Initial>, 1> kInitialRules = {{
    {"max_spin_degps", "depth_max_m", "must be >= depth_min_m",
     [](const Initial& s) { return s.depth_max_m >= s.depth_min_m; }},
}};
constexpr std::array<SpecRule<Light>, 1> kLightRules = {{
    {"sun_direction_I", "sun_direction_I",
     "must be a unit vector (norm 1 within 1e-3), or [0, 0, 0] to use sun_azimuth_deg and sun_elevation_deg",
     [](const Light& l) { return l.sun_direction_I.squaredNorm() == 0 || is_unit(l.sun_direction_I); }},
}};
constexpr std::array<SpecRule<Earth>, 1> kEarthRules = {{
    {"nadir_I", "nadir_I", "must be a unit vector (norm 1 within 1e-3)", [](const Earth& e) { return is_unit(e.nadir_I); }},
}};
constexpr std::array<SpecRule<Eclipse>, 1> kEclipseRules = {{
    {"end_s", "end_s", "must be >= start_s", [](const Eclipse& e) { return e.end_s >= e.start_s; }},
}};
constexpr std::array<SpecRule<LightRandom>, 3> kLightRandomRules = {{
    {"sun_azimuth_max_deg", "sun_azimuth_max_deg", "must be >= sun_azimuth_min_deg",
     [](const LightRandom& r) { return r.sun_azimuth_max_deg >= r.sun_azimuth_min_deg; }},
    {"sun_elevation_max_deg", "sun_elevation_max_deg", "must be >= sun_elevation_min_deg",
     [](const LightRandom& r) { return r.sun_elevation_max_deg >= r.sun_elevation_min_deg; }},
    {"irradiance_max", "irradiance_max", "must be >= irradiance_min",
     [](const LightRandom& r) { return r.irradiance_max >= r.irradiance_min; }},
}};

}  // namespace

template <> std::span<const SpecField<Top>> spec_fields<Top>() { return kTop; }
template <> std::span<const SpecField<Chaser>> spec_fields<Chaser>() { return kChaser; }
template <> std::span<const SpecField<Camera>> spec_fields<Camera>() { return kCamera; }
template <> std::span<const SpecField<Target>> spec_fields<Target>() { return kTarget; }
template <> std::span<const SpecField<Initial>> spec_fields<Initial>() { return kInitial; }
template <> std::span<const SpecField<Perturb>> spec_fields<Perturb>() { return kPerturb; }
template <> std::span<const SpecField<Episode>> spec_fields<Episode>() { return kEpisode; }
template <> std::span<const SpecField<CameraSensor>> spec_fields<CameraSensor>() { return kCameraSensor; }
template <> std::span<const SpecField<DepthSensor>> spec_fields<DepthSensor>() { return kDepthSensor; }
template <> std::span<const SpecField<Randomise>> spec_fields<Randomise>() { return kRandomise; }
template <> std::span<const SpecField<Mesh>> spec_fields<Mesh>() { return kMesh; }
template <> std::span<const SpecField<Light>> spec_fields<Light>() { return kLight; }
template <> std::span<const SpecField<Earth>> spec_fields<Earth>() { return kEarth; }
template <> std::span<const SpecField<Eclipse>> spec_fields<Eclipse>() { return kEclipse; }
template <> std::span<const SpecField<LightRandom>> spec_fields<LightRandom>() { return kLightRandom; }
template <> std::span<const SpecField<Orbit>> spec_fields<Orbit>() { return kOrbit; }

template <> std::span<const SpecRule<Top>> spec_rules<Top>() { return {}; }
template <> std::span<const SpecRule<Chaser>> spec_rules<Chaser>() { return kChaserRules; }
template <> std::span<const SpecRule<Camera>> spec_rules<Camera>() { return kCameraRules; }
template <> std::span<const SpecRule<Target>> spec_rules<Target>() { return kTargetRules; }
template <> std::span<const SpecRule<Initial>> spec_rules<Initial>() { return kInitialRules; }
template <> std::span<const SpecRule<Perturb>> spec_rules<Perturb>() { return {}; }
template <> std::span<const SpecRule<Episode>> spec_rules<Episode>() { return {}; }
template <> std::span<const SpecRule<CameraSensor>> spec_rules<CameraSensor>() { return kCameraSensorRules; }
template <> std::span<const SpecRule<DepthSensor>> spec_rules<DepthSensor>() { return {}; }
template <> std::span<const SpecRule<Randomise>> spec_rules<Randomise>() { return kRandomiseRules; }
template <> std::span<const SpecRule<Mesh>> spec_rules<Mesh>() { return {}; }
template <> std::span<const SpecRule<Light>> spec_rules<Light>() { return kLightRules; }
template <> std::span<const SpecRule<Earth>> spec_rules<Earth>() { return kEarthRules; }
template <> std::span<const SpecRule<Eclipse>> spec_rules<Eclipse>() { return kEclipseRules; }
template <> std::span<const SpecRule<LightRandom>> spec_rules<LightRandom>() { return kLightRandomRules; }
template <> std::span<const SpecRule<Orbit>> spec_rules<Orbit>() { return kOrbitRules; }

}  // namespace avt
