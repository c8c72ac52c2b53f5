#pragma once
// The Agent interface (DESIGN.md §Agents): reset(context), act(observation) -> command,
// plus telemetry for the studio and reports. Agents never see the world or ground truth,
// except an agent explicitly named as an oracle (see needs_ground_truth below).
#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>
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

 protected:
  AgentTelemetry telemetry_;
};

// Builds the context an environment's scene implies.
AgentContext make_agent_context(const SceneSpec& scene, const Intrinsics& intrinsics, std::uint64_t seed);

}  // namespace avt
