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

TEST(DelayedEnding, TerminatesOnlyWhenLostMoreThanWSteps) {
  EpisodeSpec e;  // W = 20
  DelayedEnding ending(e);
  for (int i = 0; i < 20; ++i) EXPECT_FALSE(ending.update(false, 3.0)) << i;
  EXPECT_EQ(ending.lost_steps(), 20);
  EXPECT_TRUE(ending.update(false, 3.0));
}

TEST(DelayedEnding, RegainingViewResetsTheCount) {
  EpisodeSpec e;
  DelayedEnding ending(e);
  for (int i = 0; i < 15; ++i) ending.update(false, 1.0);
  EXPECT_FALSE(ending.update(true, 1.0));
  EXPECT_EQ(ending.lost_steps(), 0);
  for (int i = 0; i < 20; ++i) EXPECT_FALSE(ending.update(false, 1.0));
  EXPECT_TRUE(ending.update(false, 1.0));
}

TEST(DelayedEnding, FarAwayCountsAsLostEvenInView) {
  EpisodeSpec e;
  e.patience_steps = 10;
  DelayedEnding ending(e);
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(ending.update(true, 15.5));
  EXPECT_TRUE(ending.update(true, 15.5));
  ending.reset();
  EXPECT_FALSE(ending.update(true, 15.0));  // exactly 15 m is not lost
  EXPECT_EQ(ending.lost_steps(), 0);
}

}  // namespace
}  // namespace avt
