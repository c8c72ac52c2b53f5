#pragma once
// What the simulation thread hands the UI after a step or a command: the latest images,
// state, telemetry and statistics, copied out of the environment's own buffers. The UI reads
// a snapshot for as long as it likes; the simulation meanwhile fills another (latest_value.h).
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>

#include <map>
#include <vector>

#include "agents/agent.h"
#include "app/common/action_statistics.h"
#include "app/studio/sim/episode_history.h"
#include "app/studio/sim/q_history.h"
#include "engine/env/observation.h"
#include "engine/render/intrinsics.h"
#include "engine/scene/scene_spec.h"

namespace avt {

// A message from the simulation: an input error it refused (same text as the CLI) or a notice.
struct SimMessage {
  std::uint64_t id = 0;  // increments with every new message; 0 = none yet
  bool error = false;
  std::string text;
};

// The sun, the Earth and the orbit's frames, for the observer's sky overlays (panels/sky_overlay.h).
struct SkyView {
  bool lit = false;                       // the running scene has a `lighting` block (the sun gizmo edits it)
  Eigen::Vector3d sun_direction_I = Eigen::Vector3d::UnitZ();  // unit, sunlight's travel direction this episode
  bool earth_visible = false;             // the lighting block's Earth is in this episode's sky
  Eigen::Vector3d earth_nadir_I = Eigen::Vector3d::UnitY();    // unit, the lighting block's Earth direction
  OrbitModel orbit_model = OrbitModel::Free;
  Eigen::Matrix3d R_L_I = Eigen::Matrix3d::Identity();  // I into the reference orbit's LVLH frame L (boresight)
  // The line of sight at reset, which the sun's azimuth and elevation are measured from.
  Eigen::Isometry3d T_I_C0 = Eigen::Isometry3d::Identity();  // the camera at reset
  Eigen::Vector3d p_I_target0_m = Eigen::Vector3d::Zero();   // m, the tracked target at reset
};

struct SimSnapshot {
  std::uint64_t sequence = 0;          // publications so far
  std::uint64_t commands_applied = 0;  // commands handled so far (the UI knows how many it sent)

  // Images of the latest step, RGB order.
  cv::Mat camera_rgb;     // CV_8UC3 H x W, the observation the agent saw
  cv::Mat depth_color;    // CV_8UC3 H x W, observation depth in a colour map (black = nothing in range)
  cv::Mat observer_rgb;   // CV_8UC3, the observer view from T_I_O
  cv::Mat observer_mask;  // CV_8UC1, object ids of the observer view (target i: i + 1)
  Eigen::Isometry3d T_I_O = Eigen::Isometry3d::Identity();  // observer pose the view was drawn from
  Eigen::Isometry3d T_I_C = Eigen::Isometry3d::Identity();  // chaser camera pose
  Intrinsics camera;                                         // chaser camera model
  Intrinsics observer;                                       // observer view model
  Eigen::Vector3d r_star_m = Eigen::Vector3d(0, 0, 5);       // m, desired target position in C
  SkyView sky;                                               // sun, Earth and LVLH of the running episode

  // State of the episode (ground truth; the UI may show it, agents never get it).
  StepInfo info;              // mask released
  int step = 0;               // steps since reset
  double time_s = 0;          // s of simulated time
  double reward = 0;          // last step's reward
  double episode_return = 0;  // sum of rewards since reset
  double propellant_kg = 0;   // kg, the propellant of info.delta_v_mps by the rocket equation (the scene's mass and Isp)
  bool ended = false;         // the last step terminated or truncated the episode
  int action = -1;            // last discrete action, -1 for none / continuous
  std::uint64_t seed = 0;     // this episode's seed
  EpisodeSeries series;       // recent per-step series of this episode

  // The agent and how the simulation runs.
  std::string agent_spec;     // registry spec, e.g. "pbvs:kcf"
  std::string agent_name;     // the agent's own name, e.g. "pbvs-kcf"
  AgentTelemetry telemetry;   // of the last decision
  std::vector<QDecision> q_history;  // Q-values of this episode's decisions (agents that report them)
  ActionStatistics episode_actions;                        // actions chosen this episode
  std::map<std::string, ActionStatistics> session_actions; // since the studio started, per agent spec
  bool playing = false;
  double speed = 1.0;               // unitless, simulated per wall time
  bool as_fast_as_possible = false;
  double steps_per_s = 0;           // measured steps per wall second

  // The session.
  std::string scene_name;
  int target_count = 0;
  int episodes = 0;           // finished episodes
  double ael = 0;             // steps, mean episode length of the session
  double aer = 0;             // mean episode return of the session
  bool camera_recording = false;
  int camera_video_frames = 0;
  SimMessage message;         // the latest message
  std::uint64_t scene_refusals = 0;  // scenes sent with Reset that the engine refused so far
};

}  // namespace avt
