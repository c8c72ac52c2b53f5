#pragma once
// Kinematic state of one rigid body, expressed in the inertial frame I.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace avt {

struct BodyState {
  Eigen::Vector3d p_I_m = Eigen::Vector3d::Zero();            // m, body origin in I
  Eigen::Quaterniond q_I_B = Eigen::Quaterniond::Identity();  // rotates body coords into I
  Eigen::Vector3d v_I_mps = Eigen::Vector3d::Zero();          // m/s, linear velocity in I
  Eigen::Vector3d w_I_radps = Eigen::Vector3d::Zero();        // rad/s, angular velocity in I
};

}  // namespace avt
