#include "agents/oracle/oracle_agent.h"

#include <cassert>

#include "engine/image/cv_image.h"

namespace avt {

void OracleAgent::reset(const AgentContext& context) {
  servo_.reset(context);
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
  const ChaserCommand command = servo_.command(*p_C_T_true_m_, observation.step);
  servo_.report(telemetry_);
  return command;
}

}  // namespace avt
