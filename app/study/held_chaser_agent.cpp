#include "app/study/held_chaser_agent.h"

#include "engine/env/action_set.h"

namespace avt {

namespace {
constexpr double kZeroCommand = 1e-9;  // command units; below this a command means "stay"
}  // namespace

int discrete_action_of(const ChaserCommand& command) {
  if (command.action >= 0) return command.action;
  if (command.u_B.norm() < kZeroCommand) return 0;
  // Largest cosine between the command and an action direction.
  int best = 0;
  double best_cosine = 0;
  const Eigen::Vector3d u = command.u_B.normalized();
  for (int a = 1; a < kActionCount; ++a) {
    const double cosine = u.dot(action_directions()[a].normalized());
    if (cosine > best_cosine) best = a, best_cosine = cosine;
  }
  return best;
}

void HeldChaserAgent::reset(const AgentContext& context) {
  chaser_ = context.chaser;
  chosen_.clear();
  inner_.reset(context);
}

ChaserCommand HeldChaserAgent::act(const Observation& observation) {
  chosen_.push_back(discrete_action_of(inner_.act(observation)));
  return command_from_action(0, chaser_);
}

}  // namespace avt
