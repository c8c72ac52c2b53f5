#include "engine/scene/scene_fields.h"

#include <array>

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
using Mesh = MeshImportLimits;

// $: the scene's label and default seed (the nested objects follow in scene_json.cpp).
constexpr std::array<SpecField<Top>, 2> kTop = {{
    {.key = "name", .member = &Top::name, .unit = "",
     .help = "label shown in progress lines and reports"},
    {.key = "seed", .member = &Top::seed, .unit = "",
     .help = "default episode seed; `avt run --seed N` overrides it. Same scene + same seed: identical trajectory"},
}};

// $.chaser: the free-floating box that carries the camera (paper §II-A).
constexpr std::array<SpecField<Chaser>, 7> kChaser = {{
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
constexpr std::array<SpecField<Target>, 7> kTarget = {{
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

// $.episode: paper §II-C, the reward and the delayed ending.
constexpr std::array<SpecField<Episode>, 9> kEpisode = {{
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
constexpr std::array<SpecRule<Target>, 1> kTargetRules = {{
    {"mesh_path", "model", "give exactly one of \"model\" (a library name) or \"mesh_path\"",
     [](const Target& t) { return t.model.empty() != t.mesh_path.empty(); }},
}};
constexpr std::array<SpecRule<Initial>, 1> kInitialRules = {{
    {"max_spin_degps", "depth_max_m", "must be >= depth_min_m",
     [](const Initial& s) { return s.depth_max_m >= s.depth_min_m; }},
}};

}  // namespace

template <> std::span<const SpecField<Top>> spec_fields<Top>() { return kTop; }
template <> std::span<const SpecField<Chaser>> spec_fields<Chaser>() { return kChaser; }
template <> std::span<const SpecField<Camera>> spec_fields<Camera>() { return kCamera; }
template <> std::span<const SpecField<Target>> spec_fields<Target>() { return kTarget; }
template <> std::span<const SpecField<Initial>> spec_fields<Initial>() { return kInitial; }
template <> std::span<const SpecField<Perturb>> spec_fields<Perturb>() { return kPerturb; }
template <> std::span<const SpecField<Episode>> spec_fields<Episode>() { return kEpisode; }
template <> std::span<const SpecField<Mesh>> spec_fields<Mesh>() { return kMesh; }

template <> std::span<const SpecRule<Top>> spec_rules<Top>() { return {}; }
template <> std::span<const SpecRule<Chaser>> spec_rules<Chaser>() { return {}; }
template <> std::span<const SpecRule<Camera>> spec_rules<Camera>() { return kCameraRules; }
template <> std::span<const SpecRule<Target>> spec_rules<Target>() { return kTargetRules; }
template <> std::span<const SpecRule<Initial>> spec_rules<Initial>() { return kInitialRules; }
template <> std::span<const SpecRule<Perturb>> spec_rules<Perturb>() { return {}; }
template <> std::span<const SpecRule<Episode>> spec_rules<Episode>() { return {}; }
template <> std::span<const SpecRule<Mesh>> spec_rules<Mesh>() { return {}; }

}  // namespace avt
