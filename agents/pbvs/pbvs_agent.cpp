#include "agents/pbvs/pbvs_agent.h"

#include "agents/pbvs/frustum_average.h"
#include "agents/pbvs/initial_box.h"
#include "engine/env/pointing_law.h"
#include "engine/image/cv_image.h"

namespace avt {

std::string PbvsAgent::name() const { return std::string("pbvs-") + to_string(tracker_.kind()); }

void PbvsAgent::reset(const AgentContext& context) {
  context_ = context;
  servo_.reset(context);
  phase_ = Phase::WaitingForTarget;
  telemetry_ = AgentTelemetry{};
}

bool PbvsAgent::locate(const Observation& observation) {
  switch (phase_) {
    // The first box comes from depth; the tracker starts on it (and is never restarted).
    case Phase::WaitingForTarget: {
      const std::optional<cv::Rect> box = initial_box(cv_view(observation.depth_m), context_.intrinsics.far_m);
      if (!box) return false;
      tracker_.init(cv_view(observation.rgb), *box);
      telemetry_.box = *box;
      phase_ = Phase::Tracking;
      return true;
    }
    case Phase::Tracking:
      if (tracker_.update(cv_view(observation.rgb), telemetry_.box)) return true;
      phase_ = Phase::Lost;
      return false;
    case Phase::Lost: return false;
  }
  return false;
}

Eigen::Vector3d PbvsAgent::pointing_turn(bool located) const {
  // A controlled chaser turns its camera onto the box's centre (engine/env/pointing_law.h).
  if (!located || context_.chaser.attitude != AttitudeMode::Controlled) return Eigen::Vector3d::Zero();
  const cv::Rect2d& box = telemetry_.box;
  return turn_towards_pixel_C(context_.intrinsics, box.x + box.width / 2, box.y + box.height / 2);
}

ChaserCommand PbvsAgent::act(const Observation& observation) {
  // 2-D tracking, then the frustum average of the depth inside the box (Eq. 10-11).
  const bool located = locate(observation);
  telemetry_.tracker_ok = phase_ == Phase::Tracking;
  const std::optional<Eigen::Vector3d> p_C_T =
      located ? frustum_average(cv_view(observation.depth_m), cv::Rect(telemetry_.box), context_.intrinsics) : std::nullopt;
  telemetry_.has_estimate = p_C_T.has_value();
  ChaserCommand command = servo_.hold();
  if (p_C_T) {
    // PID on the estimate; the estimate and the terms go to the telemetry.
    telemetry_.p_C_T_estimate = *p_C_T;
    command = servo_.command(*p_C_T, observation.step);
    servo_.report(telemetry_);
  }
  command.turn_C_rad = pointing_turn(located);
  return command;
}

}  // namespace avt
