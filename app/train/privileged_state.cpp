#include "app/train/privileged_state.h"

namespace avt {

PrivilegedState privileged_state(const StepInfo& info, const EpisodeSpec& episode) {
  // C is axis-aligned with B (DESIGN.md), so R_C_I is the chaser's R_B_I.
  const Eigen::Matrix3d R_C_I = info.chaser.q_I_body.toRotationMatrix().transpose();
  const Eigen::Vector3d error_C = info.p_C_T_m - episode.r_star_m;
  const Eigen::Vector3d v_target_C = info.targets.empty() ? Eigen::Vector3d::Zero()
                                                          : Eigen::Vector3d(R_C_I * info.targets.front().v_I_mps);
  const Eigen::Vector3d v_chaser_C = R_C_I * info.chaser.v_I_mps;
  PrivilegedState s{};
  for (int i = 0; i < 3; ++i) {
    s[i] = static_cast<float>(error_C[i]);
    s[3 + i] = static_cast<float>(v_target_C[i]);
    s[6 + i] = static_cast<float>(v_chaser_C[i]);
  }
  s[9] = info.in_view ? 1.0f : 0.0f;
  s[10] = static_cast<float>(info.lost_steps) / static_cast<float>(std::max(1, episode.patience_steps));
  return s;
}

}  // namespace avt
