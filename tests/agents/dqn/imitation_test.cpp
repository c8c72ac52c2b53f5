// The learner's imitation step (DqnLearner::imitate): the cross-entropy against a teacher's
// labels drives the network's argmax to them, and the step reports that agreement.
#include <gtest/gtest.h>

#include <random>

#include "agents/dqn/dqn_learner.h"
#include "agents/dqn/q_model.h"

namespace avt {
namespace {

// A 32 px ConvNet without dropout, so that a few steps can fit a batch.
NetworkSpec small_network() {
  NetworkSpec spec;
  spec.resolution_px = 32;
  spec.dropout = 0;
  return spec;
}

TEST(Imitation, CrossEntropyStepsMakeTheArgmaxTheTeachersLabel) {
  const NetworkSpec spec = small_network();
  LearnerConfig config;
  config.learning_rate = 1e-3;
  DqnLearner learner(spec, config, 5);
  // Eight random states, each labelled with its own action.
  ReplayBatch batch;
  batch.size = 8;
  std::mt19937_64 rng(3);
  for (int i = 0; i < batch.size * spec.state_bytes(); ++i) batch.states.push_back(static_cast<std::uint8_t>(rng()));
  batch.actions = {0, 1, 2, 3, 5, 7, 9, 10};
  const double first_agreement = learner.imitate(batch).mean_q;
  UpdateStats last;
  for (int step = 0; step < 150; ++step) last = learner.imitate(batch);
  EXPECT_LT(first_agreement, 0.5);
  EXPECT_DOUBLE_EQ(last.mean_q, 1.0);
  EXPECT_LT(last.loss, 0.1);
  // The acting path (inference mode) picks the label too.
  const std::vector<float> q = learner.q_values(batch.states.data(), batch.size);
  for (int i = 0; i < batch.size; ++i) EXPECT_EQ(greedy_action(q.data() + 11 * i, 11), batch.actions[i]) << i;
}

}  // namespace
}  // namespace avt
