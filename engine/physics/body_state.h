#pragma once
// Kinematic state of one rigid body, expressed in the inertial frame I. "body" is the body's
// own frame: B for the chaser, T for a target.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace avt {

struct BodyState {
  Eigen::Vector3d p_I_m = Eigen::Vector3d::Zero();               // m, body origin in I
  Eigen::Quaterniond q_I_body = Eigen::Quaterniond::Identity();  // rotates body coords into I (q_I_B, q_I_T)
  Eigen::Vector3d v_I_mps = Eigen::Vector3d::Zero();             // m/s, linear velocity in I
  Eigen::Vector3d w_I_radps = Eigen::Vector3d::Zero();           // rad/s, angular velocity in I

  // The body's pose in I (T_I_B, T_I_T).
  Eigen::Isometry3d T_I_body() const {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = q_I_body.toRotationMatrix();
    T.translation() = p_I_m;
    return T;
  }
};

}  // namespace avt
