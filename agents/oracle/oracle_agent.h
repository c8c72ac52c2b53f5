#pragma once
// The oracle: the PBVS controller (same PID, same gains) fed the TRUE p_C_T from the step's
// info instead of a camera estimate. It is an upper bound on what PBVS could reach with
// perfect perception, never a competitor: its name says so wherever it is shown.
#include <optional>

#include "agents/agent.h"
#include "agents/pbvs/position_servo.h"

namespace avt {

class OracleAgent : public Agent {
 public:
  // `gains` replaces the fixed PBVS gains; only for gain studies, never from the registry.
  explicit OracleAgent(std::optional<PidGains> gains = std::nullopt) : servo_(gains) {}
  std::string name() const override { return "oracle (upper bound)"; }
  void reset(const AgentContext& context) override;
  // The one agent allowed ground truth (agent.h): callers pass each step's info before act().
  bool needs_ground_truth() const override { return true; }
  void observe_ground_truth(const StepInfo& info) override;
  ChaserCommand act(const Observation& observation) override;

 private:
  PositionServo servo_;
  std::optional<Eigen::Vector3d> p_C_T_true_m_;  // m, target in C at the current step
  cv::Rect true_box_;                            // px, box of the target's mask (for overlays)
  bool turns_ = false;                           // chaser.attitude controlled: point at the true centre
};

}  // namespace avt
