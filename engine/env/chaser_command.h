#pragma once
// What an agent asks of the chaser for one control period.
#include <Eigen/Core>

namespace avt {

struct ChaserCommand {
  // In B. Force mode: N; velocity mode: m/s; position mode: m to move this period.
  Eigen::Vector3d u_B = Eigen::Vector3d::Zero();
  int action = -1;  // the discrete action it came from (0..10), or -1 for a continuous command
  // rad, rotation vector in C: turn the camera by it from its attitude at the start of the
  // step (chaser.attitude controlled; a fixed chaser ignores it). Zero holds the attitude.
  // engine/env/pointing_law.h makes one from an image point.
  Eigen::Vector3d turn_C_rad = Eigen::Vector3d::Zero();
};

}  // namespace avt
