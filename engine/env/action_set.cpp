#include "engine/env/action_set.h"

#include <cassert>
#include <numbers>

namespace avt {

const std::array<Eigen::Vector3d, kActionCount>& action_directions() {
  static const std::array<Eigen::Vector3d, kActionCount> directions = {{
      {0, 0, 0}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1},
      {0, 0, -1}, {1, 1, 0}, {-1, 1, 0}, {1, -1, 0}, {-1, -1, 0}}};
  return directions;
}

double action_unit(const ChaserSpec& chaser) {
  switch (chaser.actuator) {
    case ActuatorMode::Force: return chaser.max_force_n;
    case ActuatorMode::Velocity: return chaser.max_speed_mps;
    case ActuatorMode::Position: return chaser.position_step_m;
  }
  return 0;
}

ChaserCommand command_from_action(int action, const ChaserSpec& chaser) {
  assert(action >= 0 && action < kActionCount);
  return {action_directions()[action] * action_unit(chaser), action};
}

ChaserCommand command_from_continuous(const Eigen::Vector3d& a, const ChaserSpec& chaser) {
  ChaserCommand command;
  command.u_B = a.cwiseMax(-1.0).cwiseMin(1.0) * action_unit(chaser);
  return command;
}

int continuous_action_size(const ChaserSpec& chaser) { return chaser.attitude == AttitudeMode::Controlled ? 6 : 3; }

Eigen::Vector3d turn_from_continuous(const Eigen::Vector3d& b, const ChaserSpec& chaser) {
  const double w_max_radps = chaser.max_body_rate_degps * std::numbers::pi / 180.0;
  const double band_edge_rad = 2.0 * chaser.attitude_damping * w_max_radps / chaser.attitude_bandwidth_radps;
  return b.cwiseMax(-1.0).cwiseMin(1.0) * band_edge_rad;
}

ChaserCommand command_from_continuous_action(const double* a, const ChaserSpec& chaser) {
  ChaserCommand command = command_from_continuous(Eigen::Vector3d(a[0], a[1], a[2]), chaser);
  if (continuous_action_size(chaser) == 6) command.turn_C_rad = turn_from_continuous(Eigen::Vector3d(a[3], a[4], a[5]), chaser);
  return command;
}

}  // namespace avt
