// The auxiliary p_C_T head (--aux-position): its squared error against the batch's frame floats
// joins the TD loss, so the head fits known targets, and only when its weight is on.
#include <gtest/gtest.h>

#include <random>

#include "agents/dqn/dqn_learner.h"

namespace avt {
namespace {

// Eight random states, terminal transitions (the TD target is the reward), and a random
// target in [-1, 1]^3 for each state's auxiliary head.
ReplayBatch batch_with_targets(const NetworkSpec& spec) {
  ReplayBatch batch;
  batch.size = 8;
  std::mt19937_64 rng(17);
  for (int i = 0; i < batch.size * spec.state_bytes(); ++i) batch.states.push_back(static_cast<std::uint8_t>(rng()));
  batch.next_states = batch.states;
  batch.actions = {0, 1, 2, 3, 4, 5, 6, 7};
  batch.rewards.assign(8, 1.0f);
  batch.terminal.assign(8, 1.0f);
  std::uniform_real_distribution<float> target(-1, 1);
  for (int i = 0; i < 8 * 3; ++i) batch.frame_floats.push_back(target(rng));
  return batch;
}

// The auxiliary loss after `steps` TD updates, over the first update's.
double aux_loss_ratio(double weight, int steps) {
  NetworkSpec spec;
  spec.resolution_px = 32;
  spec.dropout = 0;
  spec.aux_outputs = 3;
  LearnerConfig config;
  config.learning_rate = 1e-3;
  config.aux_weight = weight;
  DqnLearner learner(spec, config, 5);
  const ReplayBatch batch = batch_with_targets(spec);
  const double first = learner.update(batch).aux_loss;
  UpdateStats last;
  for (int step = 0; step < steps; ++step) last = learner.update(batch);
  EXPECT_GT(first, 0.1);  // random targets of variance 1/3 against an untrained head
  return last.aux_loss / first;
}

TEST(AuxiliaryHead, FitsItsTargetsWhenWeightedAndIsLeftAloneWhenNot) {
  EXPECT_LT(aux_loss_ratio(1.0, 200), 0.1);
  EXPECT_GT(aux_loss_ratio(0.0, 200), 0.5);
}

}  // namespace
}  // namespace avt
