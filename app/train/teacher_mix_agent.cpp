#include "app/train/teacher_mix_agent.h"

#include "agents/registry.h"
#include "engine/io/input_error.h"

namespace avt {

TeacherMixAgent::TeacherMixAgent(const std::string& teacher_spec, bool labels, const DqnLearner& learner,
                                 const FrameHistory& history, std::mt19937_64& rng)
    : EpsilonGreedyAgent(learner, history, rng),
      teacher_spec_(teacher_spec),
      labels_(labels),
      teacher_(make_agent(teacher_spec)),
      rng_(rng) {}

void TeacherMixAgent::reset(const AgentContext& context) {
  EpsilonGreedyAgent::reset(context);
  teacher_->reset(context);
  decisions_ = agreed_ = 0;
}

ChaserCommand TeacherMixAgent::act(const Observation& observation) {
  const ChaserCommand taught = teacher_->act(observation);
  if (taught.action < 0)
    throw InputError("command line", "--teacher",
                     "\"" + teacher_spec_ + "\" does not choose among the 11 discrete actions under --actuator here (use oracle:discrete)");
  teacher_action_ = taught.action;
  // The student decides every step: its Q-values and agreement are logged either way.
  const ChaserCommand own = EpsilonGreedyAgent::act(observation);
  ++decisions_;
  if (greedy() == taught.action) ++agreed_;
  const bool teacher_flies = std::uniform_real_distribution<double>(0, 1)(rng_) < beta_;
  return teacher_flies ? taught : own;
}

}  // namespace avt
