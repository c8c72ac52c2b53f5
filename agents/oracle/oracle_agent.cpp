#include "agents/oracle/oracle_agent.h"

#include <cassert>

#include "engine/env/pointing_law.h"
#include "engine/image/cv_image.h"

namespace avt {

void OracleAgent::reset(const AgentContext& context) {
  servo_.reset(context);
  turns_ = context.chaser.attitude == AttitudeMode::Controlled;
  p_C_T_true_m_.reset();
  telemetry_ = AgentTelemetry{};
}

void OracleAgent::observe_ground_truth(const StepInfo& info) {
  p_C_T_true_m_ = info.p_C_T_m;
  true_box_ = to_cv(info.bbox);
}

ChaserCommand OracleAgent::act(const Observation& observation) {
  // The caller must have handed over this step's ground truth (needs_ground_truth()).
  assert(p_C_T_true_m_ && "OracleAgent::act without observe_ground_truth");
  telemetry_.box = true_box_;
  telemetry_.tracker_ok = true;
  telemetry_.has_estimate = true;
  telemetry_.p_C_T_estimate = *p_C_T_true_m_;
  ChaserCommand command = servo_.command(*p_C_T_true_m_, observation.step);
  servo_.report(telemetry_);
  // A controlled chaser points at the true centre (engine/env/pointing_law.h).
  if (turns_) command.turn_C_rad = turn_towards_C(*p_C_T_true_m_);
  return command;
}

}  // namespace avt
