#pragma once
// What an agent asks of the chaser for one control period.
#include <Eigen/Core>

namespace avt {

struct ChaserCommand {
  // In B. Force mode: N; velocity mode: m/s; position mode: m to move this period.
  Eigen::Vector3d u_B = Eigen::Vector3d::Zero();
  int action = -1;  // the discrete action it came from (0..10), or -1 for a continuous command
};

}  // namespace avt
