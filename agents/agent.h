#pragma once
// The Agent interface (DESIGN.md §Agents): reset(context), act(observation) -> command,
// plus telemetry for the studio and reports. Agents never see the world or ground truth,
// except an agent explicitly named as an oracle (see needs_ground_truth below).
#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/env/chaser_command.h"
#include "engine/env/observation.h"
#include "engine/render/intrinsics.h"
#include "engine/scene/scene_spec.h"

namespace avt {

// What an agent may know before the episode: the sensor and actuator, never the world.
struct AgentContext {
  Intrinsics intrinsics;                                   // camera model (Eq. 4)
  ChaserSpec chaser;                                       // actuator mode and bounds
  Eigen::Vector3d r_star_m = Eigen::Vector3d(0, 0, 5);     // m, desired target position in C
  double control_period_s = 0.1;                           // s, nominal time between act() calls
  std::uint64_t seed = 0;                                  // for the agent's own randomness
};

// What an agent reports about its last decision, for overlays and logs.
struct AgentTelemetry {
  std::vector<double> q_values;                            // DQN action values (11), if any
  cv::Rect2d box;                                          // px, tracker box, if any
  bool tracker_ok = false;                                 // tracker reported success
  bool has_estimate = false;                               // p_C_T_estimate is valid
  Eigen::Vector3d p_C_T_estimate = Eigen::Vector3d::Zero(); // m, estimated target position in C
  Eigen::Vector3d pid_p = Eigen::Vector3d::Zero();         // PID proportional term (command units)
  Eigen::Vector3d pid_i = Eigen::Vector3d::Zero();         // PID integral term
  Eigen::Vector3d pid_d = Eigen::Vector3d::Zero();         // PID derivative term
};

// What an agent was built for (the EnvPool lesson: interfaces carry their specs). Checked
// where the agent meets an environment (agents/agent_fit.h); an empty field accepts anything.
struct AgentRequirements {
  std::string declared_by;                 // who states them, for messages: "model assets/models/x.avtdqn"
  std::optional<ActuatorMode> actuator;    // the chaser's actuator mode
  std::optional<double> action_scale;      // N, m/s or m: that actuator's bound, the 11 actions' scale
  std::optional<CameraSpec> camera;        // resolution (px), field of view (deg), far clip (m); near unchecked
  std::optional<double> depth_far_m;       // m, the depth divisor, when the camera is not known in full
};

class Agent {
 public:
  virtual ~Agent() = default;
  virtual std::string name() const = 0;
  virtual void reset(const AgentContext& context) = 0;
  virtual ChaserCommand act(const Observation& observation) = 0;
  virtual const AgentTelemetry& telemetry() const { return telemetry_; }

  // Ground truth is for oracles only. Only an agent explicitly named as an oracle (its name()
  // says "oracle" and marks it as an upper bound) may return true here. Callers (run, eval,
  // studio) then call observe_ground_truth(info) with the current step's info right before
  // each act(); for every other agent they never call it, so StepInfo cannot leak.
  virtual bool needs_ground_truth() const { return false; }
  virtual void observe_ground_truth(const StepInfo&) {}

  // The scene this agent was built for; the default accepts any.
  virtual AgentRequirements requirements() const { return {}; }
  // --allow-mismatch: the episode loop then runs the agent in a scene it does not fit (the
  // caller logs the differences, agents/agent_fit.h).
  void accept_spec_mismatch() { spec_mismatch_accepted_ = true; }
  bool spec_mismatch_accepted() const { return spec_mismatch_accepted_; }

 protected:
  AgentTelemetry telemetry_;

 private:
  bool spec_mismatch_accepted_ = false;
};

// Builds the context an environment's scene implies.
AgentContext make_agent_context(const SceneSpec& scene, const Intrinsics& intrinsics, std::uint64_t seed);

}  // namespace avt
