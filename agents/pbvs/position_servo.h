#pragma once
// The control half of PBVS (paper §III-B): a PID on p_C_T - r* turned into a chaser command.
// Shared by the PBVS agents (estimated p_C_T) and the oracle (true p_C_T).
#include <optional>

#include "agents/agent.h"
#include "agents/pbvs/pid_controller.h"

namespace avt {

class PositionServo {
 public:
  // `gains` replaces the fixed per-mode gains; only for gain studies (agents/pbvs/README.md).
  explicit PositionServo(std::optional<PidGains> gains = std::nullopt) : gains_override_(gains) {}
  // Picks the fixed gains of the context's actuator mode and forgets the last episode.
  // An override keeps its own gains but takes its output limit from the actuator.
  void reset(const AgentContext& context);
  // The command for the target seen at p_C_T_estimate (m, in C) at step `step`.
  // Sign: a target farther than r* (positive error) needs the chaser to move +z, which
  // reduces p_C_T.z, so u = +PID(error). In position mode the PID output (a displacement)
  // is mapped to the nearest of the 11 discrete actions.
  ChaserCommand command(const Eigen::Vector3d& p_C_T_estimate_m, int step);
  // What the servo does without a measurement: action 0 (see pbvs_agent.h for why).
  ChaserCommand hold() const;
  // Copies the last P, I and D terms into the telemetry.
  void report(AgentTelemetry& telemetry) const;

 private:
  ChaserSpec chaser_;
  Eigen::Vector3d r_star_m_ = Eigen::Vector3d(0, 0, 5);  // m, desired target position in C
  double period_s_ = 0.1;                                // s, nominal control period
  std::optional<PidGains> gains_override_;
  PidController pid_;
  int last_step_ = -1;  // steps, of the last update (-1: none)
};

}  // namespace avt
