#include "app/common/trajectory_log.h"

namespace avt {

namespace {
std::vector<std::string> header() {
  return {"step", "time_s", "chaser_x_m", "chaser_y_m", "chaser_z_m", "chaser_vx_mps", "chaser_vy_mps",
          "chaser_vz_mps", "target_x_m", "target_y_m", "target_z_m", "target_qw", "target_qx", "target_qy",
          "target_qz", "p_C_T_x_m", "p_C_T_y_m", "p_C_T_z_m", "action", "reward", "in_view", "error_m",
          "collision", "lost_steps", "push_x_N", "push_y_N", "push_z_N", "chaser_qw", "chaser_qx", "chaser_qy",
          "chaser_qz", "pointing_error_deg"};
}
}  // namespace

TrajectoryLog::TrajectoryLog(const std::filesystem::path& path) : csv_(path, header()) {}

void TrajectoryLog::write(const StepResult& r, int action) {
  const StepInfo& i = r.info;
  const BodyState& target = i.targets.at(0);
  csv_.write_row({std::to_string(r.observation.step), csv_number(r.observation.time_s),
                  csv_number(i.chaser.p_I_m.x()), csv_number(i.chaser.p_I_m.y()), csv_number(i.chaser.p_I_m.z()),
                  csv_number(i.chaser.v_I_mps.x()), csv_number(i.chaser.v_I_mps.y()),
                  csv_number(i.chaser.v_I_mps.z()), csv_number(target.p_I_m.x()), csv_number(target.p_I_m.y()),
                  csv_number(target.p_I_m.z()), csv_number(target.q_I_body.w()), csv_number(target.q_I_body.x()),
                  csv_number(target.q_I_body.y()), csv_number(target.q_I_body.z()), csv_number(i.p_C_T_m.x()),
                  csv_number(i.p_C_T_m.y()), csv_number(i.p_C_T_m.z()), std::to_string(action), csv_number(r.reward),
                  i.in_view ? "1" : "0", csv_number(i.error_m), i.collision ? "1" : "0",
                  std::to_string(i.lost_steps), csv_number(i.push_I_N.x()), csv_number(i.push_I_N.y()),
                  csv_number(i.push_I_N.z()), csv_number(i.chaser.q_I_body.w()), csv_number(i.chaser.q_I_body.x()),
                  csv_number(i.chaser.q_I_body.y()), csv_number(i.chaser.q_I_body.z()),
                  csv_number(i.pointing_error_deg)});
}

}  // namespace avt
