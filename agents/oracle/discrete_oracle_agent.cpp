#include "agents/oracle/discrete_oracle_agent.h"

#include <cassert>
#include <limits>

#include "engine/env/action_set.h"
#include "engine/env/pointing_law.h"
#include "engine/image/cv_image.h"

namespace avt {

void DiscreteOracleAgent::reset(const AgentContext& context) {
  context_ = context;
  truth_.reset();
  telemetry_ = AgentTelemetry{};
}

Eigen::Vector3d DiscreteOracleAgent::chaser_displacement_C(int action, const Eigen::Vector3d& v_C_mps) const {
  const ChaserSpec& chaser = context_.chaser;
  const double dt_s = context_.control_period_s;
  const Eigen::Vector3d& direction = action_directions()[action];
  switch (chaser.actuator) {
    // The servo moves the chaser one step per period; the velocity command holds all period.
    case ActuatorMode::Position: return direction * chaser.position_step_m;
    case ActuatorMode::Velocity: return direction * chaser.max_speed_mps * dt_s;
    // Constant force over the period on top of the current velocity.
    case ActuatorMode::Force:
      return v_C_mps * dt_s + 0.5 * direction * (chaser.max_force_n / chaser.mass_kg) * dt_s * dt_s;
  }
  return Eigen::Vector3d::Zero();
}

ChaserCommand DiscreteOracleAgent::act(const Observation&) {
  assert(truth_ && "DiscreteOracleAgent::act without observe_ground_truth");
  const StepInfo& truth = *truth_;
  // Velocities in C (axis-aligned with B): the target's drift and the chaser's own motion.
  const Eigen::Matrix3d R_C_I = truth.chaser.q_I_body.toRotationMatrix().transpose();
  const Eigen::Vector3d v_chaser_C = R_C_I * truth.chaser.v_I_mps;
  const Eigen::Vector3d target_drift_C =
      R_C_I * truth.targets.front().v_I_mps * context_.control_period_s;
  int best = 0;
  double best_error_m = std::numeric_limits<double>::infinity();
  telemetry_.q_values.assign(kActionCount, 0);
  for (int action = 0; action < kActionCount; ++action) {
    const Eigen::Vector3d next_p_C_T = truth.p_C_T_m + target_drift_C - chaser_displacement_C(action, v_chaser_C);
    const double error_m = (next_p_C_T - context_.r_star_m).norm();
    telemetry_.q_values[action] = -error_m;  // shown as "values": the negated predicted error
    if (error_m < best_error_m - 1e-12) best = action, best_error_m = error_m;
  }
  telemetry_.box = to_cv(truth.bbox);
  telemetry_.tracker_ok = true;
  telemetry_.has_estimate = true;
  telemetry_.p_C_T_estimate = truth.p_C_T_m;
  ChaserCommand command = command_from_action(best, context_.chaser);
  // A controlled chaser points at the true centre (engine/env/pointing_law.h).
  if (context_.chaser.attitude == AttitudeMode::Controlled) command.turn_C_rad = turn_towards_C(truth.p_C_T_m);
  return command;
}

}  // namespace avt
