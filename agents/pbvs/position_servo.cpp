#include "agents/pbvs/position_servo.h"

#include <algorithm>

#include "agents/pbvs/pbvs_gains.h"
#include "engine/env/action_set.h"

namespace avt {

namespace {

// The discrete action whose command lies closest to the continuous command u_B.
int nearest_action(const Eigen::Vector3d& u_B, const ChaserSpec& chaser) {
  int best = 0;
  double best_distance = (u_B - command_from_action(0, chaser).u_B).squaredNorm();
  for (int action = 1; action < kActionCount; ++action) {
    const double distance = (u_B - command_from_action(action, chaser).u_B).squaredNorm();
    if (distance < best_distance) best = action, best_distance = distance;
  }
  return best;
}

}  // namespace

void PositionServo::reset(const AgentContext& context) {
  chaser_ = context.chaser;
  r_star_m_ = context.r_star_m;
  period_s_ = context.control_period_s;
  // The saturation is always the actuator's, whoever chose the gains.
  PidGains gains = gains_override_.value_or(pbvs_gains(chaser_));
  gains.output_limit = action_unit(chaser_);
  pid_ = PidController(gains);
  last_step_ = -1;
}

ChaserCommand PositionServo::command(const Eigen::Vector3d& p_C_T_estimate_m, int step) {
  // Steps without a measurement in between stretch the PID's time step.
  const int elapsed_steps = last_step_ < 0 ? 1 : std::max(1, step - last_step_);
  last_step_ = step;
  const Eigen::Vector3d u_B = pid_.update(p_C_T_estimate_m - r_star_m_, elapsed_steps * period_s_);
  if (chaser_.actuator == ActuatorMode::Position) return command_from_action(nearest_action(u_B, chaser_), chaser_);
  return ChaserCommand{u_B, -1};
}

ChaserCommand PositionServo::hold() const { return command_from_action(0, chaser_); }

void PositionServo::report(AgentTelemetry& telemetry) const {
  telemetry.pid_p = pid_.terms().p;
  telemetry.pid_i = pid_.terms().i;
  telemetry.pid_d = pid_.terms().d;
}

}  // namespace avt
