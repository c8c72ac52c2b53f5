#pragma once
// The PBVS baseline of paper §III (DESIGN.md §Agents, pbvs): first box from depth, an OpenCV
// tracker on colour, the frustum average of the depth in the box, and a PID on p_C_T - r*.
//
// Failure policy: re-initialisation is forbidden. Once the tracker reports a loss it is never
// asked again, and the agent holds: it commands action 0 for the rest of the episode. In
// force mode that leaves the chaser coasting at its current velocity; in velocity mode it
// stops. Replaying the last command instead would keep thrusting blindly. The same hold is
// used for a step whose box has no valid depth, and before the first box is found.
//
// A chaser whose attitude is controlled also turns its camera onto the box's centre each
// step (the pointing law, engine/env/pointing_law.h), from the tracker's box alone: it keeps
// pointing while the box has no depth, and holds its attitude once the tracker is lost.
#include <optional>

#include "agents/agent.h"
#include "agents/pbvs/position_servo.h"
#include "agents/pbvs/visual_tracker.h"

namespace avt {

class PbvsAgent : public Agent {
 public:
  // `gains` replaces the fixed gains; only for gain studies, never from the registry.
  explicit PbvsAgent(TrackerKind kind, std::optional<PidGains> gains = std::nullopt) : tracker_(kind), servo_(gains) {}
  std::string name() const override;  // "pbvs-kcf", ...
  void reset(const AgentContext& context) override;
  ChaserCommand act(const Observation& observation) override;

 private:
  // Where the tracker is in its one-way life within an episode.
  enum class Phase { WaitingForTarget, Tracking, Lost };
  // Finds and follows the box; false when there is none to measure this step.
  bool locate(const Observation& observation);
  // The camera's turn onto the box centre (controlled attitude), zero without a box.
  Eigen::Vector3d pointing_turn(bool located) const;

  AgentContext context_;
  VisualTracker tracker_;
  PositionServo servo_;
  Phase phase_ = Phase::WaitingForTarget;
};

}  // namespace avt
