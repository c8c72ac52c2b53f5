#include "engine/env/reward.h"

#include <gtest/gtest.h>

namespace avt {
namespace {

TEST(Reward, PlusOneInViewMinusFiveOutMinusLambdaError) {
  EpisodeSpec e;
  EXPECT_DOUBLE_EQ(step_reward(e, true, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(step_reward(e, true, 2.5), 1.0 - 2.5);
  EXPECT_DOUBLE_EQ(step_reward(e, false, 3.0), -5.0 - 3.0);
  e.lambda = 0.1;  // the SNCOAT evaluation weight
  EXPECT_DOUBLE_EQ(step_reward(e, true, 2.0), 1.0 - 0.2);
}

TEST(Reward, FuelWeightChargesTheStepsDeltaVAndIsOffByDefault) {
  EpisodeSpec e;
  // Off: the step's delta-v changes nothing, bit for bit.
  EXPECT_EQ(step_reward(e, true, 2.5, 0.7), step_reward(e, true, 2.5));
  e.fuel_weight = 2.0;  // s/m
  EXPECT_DOUBLE_EQ(step_reward(e, true, 2.5, 0.7), 1.0 - 2.5 - 1.4);
  EXPECT_DOUBLE_EQ(step_reward(e, false, 0.0, 0.25), -5.0 - 0.5);
}

// Feeds one step to the rule; returns whether the episode is terminated after it.
bool feed(const EndingRule& rule, int& lost_steps, bool in_view, double error_m) {
  lost_steps = rule.next_lost_steps(lost_steps, in_view, error_m);
  return rule.terminated(lost_steps);
}

TEST(DelayedEnding, TerminatesOnlyWhenLostMoreThanWSteps) {
  const EndingRule rule = EndingRule::from(EpisodeSpec{});  // W = 20
  int lost = 0;
  for (int i = 0; i < 20; ++i) EXPECT_FALSE(feed(rule, lost, false, 3.0)) << i;
  EXPECT_EQ(lost, 20);
  EXPECT_TRUE(feed(rule, lost, false, 3.0));
}

TEST(DelayedEnding, RegainingViewResetsTheCount) {
  const EndingRule rule = EndingRule::from(EpisodeSpec{});
  int lost = 0;
  for (int i = 0; i < 15; ++i) feed(rule, lost, false, 1.0);
  EXPECT_FALSE(feed(rule, lost, true, 1.0));
  EXPECT_EQ(lost, 0);
  for (int i = 0; i < 20; ++i) EXPECT_FALSE(feed(rule, lost, false, 1.0));
  EXPECT_TRUE(feed(rule, lost, false, 1.0));
}

TEST(DelayedEnding, FarAwayCountsAsLostEvenInView) {
  EpisodeSpec e;
  e.patience_steps = 10;
  const EndingRule rule = EndingRule::from(e);
  int lost = 0;
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(feed(rule, lost, true, 15.5));
  EXPECT_TRUE(feed(rule, lost, true, 15.5));
  lost = 0;
  EXPECT_FALSE(feed(rule, lost, true, 15.0));  // exactly 15 m is not lost
  EXPECT_EQ(lost, 0);
}

}  // namespace
}  // namespace avt
