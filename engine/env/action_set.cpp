#include "engine/env/action_set.h"

#include <cassert>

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

}  // namespace avt
