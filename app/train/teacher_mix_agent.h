#pragma once
// The agent that acts while a network learns beside a teacher (`avt train --teacher SPEC`):
// every step the teacher (a privileged agent, such as `oracle:discrete`, that sees the true
// state) names its action; with probability beta it is flown, otherwise the network's own
// epsilon-greedy choice. beta falls from --teacher-start to --teacher-end over the decay
// episodes. Under imitation (DAgger, Ross et al. 2011) the teacher's action is the label the
// replay stores, so late in training the labels cover the states the student itself reaches;
// under --teacher-loss td the teacher only guides exploration and the replay keeps the flown
// action.
//
// Failure policy: a teacher whose command is not one of the 11 discrete actions (command.action
// < 0, such as the PID oracle in force or velocity mode; in position mode its servo picks among
// the 11) is an InputError naming --teacher at its first decision.
#include <memory>
#include <random>
#include <string>

#include "app/train/epsilon_greedy_agent.h"

namespace avt {

class TeacherMixAgent : public EpsilonGreedyAgent {
 public:
  // labels: the teacher's actions are the network's labels (imitation), not only flown.
  TeacherMixAgent(const std::string& teacher_spec, bool labels, const DqnLearner& learner,
                  const FrameHistory& history, std::mt19937_64& rng);
  std::string name() const override { return (labels_ ? "dqn-imitation of " : "dqn guided by ") + teacher_spec_; }
  void reset(const AgentContext& context) override;
  bool needs_ground_truth() const override { return teacher_->needs_ground_truth(); }
  void observe_ground_truth(const StepInfo& info) override { teacher_->observe_ground_truth(info); }
  ChaserCommand act(const Observation& observation) override;

  void set_teacher_share(double beta) { beta_ = beta; }
  // The teacher's action at the last decision: the label of the step it led to.
  int teacher_action() const { return teacher_action_; }
  // Share of this episode's decisions where the student's greedy action equalled the teacher's.
  double agreement() const { return decisions_ > 0 ? static_cast<double>(agreed_) / decisions_ : 0; }

 private:
  std::string teacher_spec_;
  bool labels_;             // imitation (the teacher labels) rather than TD (the teacher guides)
  std::unique_ptr<Agent> teacher_;
  std::mt19937_64& rng_;
  double beta_ = 1;         // unitless, chance that the teacher's action is flown
  int teacher_action_ = -1;
  long decisions_ = 0, agreed_ = 0;
};

}  // namespace avt
