// The TD target of paper Eq. 12 on a hand-made batch, and the learner's update reaching it.
#include "agents/dqn/td_target.h"

#include <gtest/gtest.h>

#include "agents/dqn/dqn_learner.h"

namespace avt {
namespace {

TEST(TdTarget, BootstrapsFromTheBestNextActionUnlessTerminal) {
  const torch::Tensor rewards = torch::tensor({1.0f, -2.0f, 0.5f, -5.0f});
  const torch::Tensor terminal = torch::tensor({0.0f, 1.0f, 0.0f, 0.0f});
  const torch::Tensor next_q = torch::tensor({{0.0f, 3.0f, 1.0f},    // max 3
                                              {5.0f, 5.0f, 5.0f},    // terminal: ignored
                                              {-1.0f, -4.0f, -2.0f}, // max -1
                                              {0.0f, 0.0f, 0.0f}});
  const torch::Tensor y = td_targets(rewards, terminal, next_q, 0.9);
  const std::vector<float> expected = {1.0f + 0.9f * 3.0f, -2.0f, 0.5f - 0.9f, -5.0f};
  ASSERT_EQ(y.numel(), 4);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(y[i].item<float>(), expected[i], 1e-6) << i;
}

TEST(TdTarget, DoubleDqnValuesTheOnlineChoiceWithTheTargetNetwork) {
  const torch::Tensor returns = torch::tensor({1.0f, 1.0f});
  const torch::Tensor terminal = torch::tensor({0.0f, 0.0f});
  const torch::Tensor next_q_target = torch::tensor({{0.0f, 4.0f, 2.0f}, {3.0f, 1.0f, 0.0f}});
  const torch::Tensor next_q_online = torch::tensor({{0.0f, 1.0f, 5.0f}, {2.0f, 0.0f, 0.0f}});  // picks 2, then 0
  const torch::Tensor discounts = torch::tensor({0.5f, 0.25f});                                   // gamma^k of each sample
  const torch::Tensor y = td_targets(returns, terminal, next_q_target, discounts, next_q_online);
  EXPECT_NEAR(y[0].item<float>(), 1.0f + 0.5f * 2.0f, 1e-6);   // target's value of the online choice, not its max 4
  EXPECT_NEAR(y[1].item<float>(), 1.0f + 0.25f * 3.0f, 1e-6);
  // Without an online network it is Eq. 12's max, with each sample's own discount.
  const torch::Tensor plain = td_targets(returns, terminal, next_q_target, discounts, torch::Tensor());
  EXPECT_NEAR(plain[0].item<float>(), 1.0f + 0.5f * 4.0f, 1e-6);
}

TEST(TdTarget, LearnerUpdatesMoveQOfTheTakenActionToTheTarget) {
  // gamma = 0: the target is the reward itself, so Q(s, a) must converge to it.
  NetworkSpec spec;
  spec.resolution_px = 32;
  spec.dropout = 0;
  LearnerConfig config;
  config.gamma = 0;
  config.learning_rate = 1e-3;
  DqnLearner learner(spec, config, 11);
  ReplayBatch batch;
  batch.size = 4;
  std::mt19937_64 rng(2);
  for (int i = 0; i < 2 * batch.size * spec.state_bytes(); ++i)
    (i < batch.size * spec.state_bytes() ? batch.states : batch.next_states).push_back(static_cast<std::uint8_t>(rng()));
  batch.actions = {0, 3, 7, 10};
  batch.rewards = {1.0f, -2.0f, 0.5f, 3.0f};
  batch.terminal = {0, 0, 1, 0};
  double first_loss = 0, loss = 0;
  for (int step = 0; step < 300; ++step) {
    loss = learner.update(batch).loss;
    if (step == 0) first_loss = loss;
  }
  EXPECT_LT(loss, 0.01 * first_loss);
  const std::vector<float> q = learner.q_values(batch.states.data(), batch.size);
  for (int b = 0; b < batch.size; ++b) EXPECT_NEAR(q[b * 11 + batch.actions[b]], batch.rewards[b], 0.1) << b;
}

}  // namespace
}  // namespace avt
