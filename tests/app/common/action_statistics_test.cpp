// Decisions are counted in the phase of the observation they were made from.
#include "app/common/action_statistics.h"

#include <gtest/gtest.h>

namespace avt {
namespace {

StepResult observed(bool in_view, double error_m) {
  StepResult r;
  r.info.in_view = in_view;
  r.info.error_m = error_m;
  return r;
}

TEST(ActionStatistics, EachDecisionGoesToThePhaseItWasMadeIn) {
  ActionStatistics s;
  s.start_episode(observed(true, 3.0));  // in view, 3 m from r*: approach
  s.record(observed(true, 2.0), 5);      // decided at 3 m: approach
  s.record(observed(true, 0.8), 5);      // decided at 2 m: approach; now within 1 m
  s.record(observed(true, 1.5), 6);      // decided at 0.8 m: tracking
  s.record(observed(false, 9.0), 1);     // decided at 1.5 m, after reaching: still tracking
  s.record(observed(false, 9.0), 2);     // decided out of view: lost
  s.record(observed(true, 0.5), -1);     // a continuous action: not binned
  EXPECT_EQ(s.count(EpisodePhase::Approach, 5), 2);
  EXPECT_EQ(s.count(EpisodePhase::Tracking, 6), 1);
  EXPECT_EQ(s.count(EpisodePhase::Tracking, 1), 1);
  EXPECT_EQ(s.count(EpisodePhase::Lost, 2), 1);
  EXPECT_EQ(s.steps(), 5);
  EXPECT_EQ(s.unbinned(), 1);
  EXPECT_DOUBLE_EQ(s.share(EpisodePhase::Tracking, 6), 0.5);
  EXPECT_DOUBLE_EQ(s.share(5), 0.4);
  EXPECT_EQ(s.summary()["most_chosen"], 5);
}

TEST(ActionStatistics, ANewEpisodeStartsInApproachAgain) {
  ActionStatistics s;
  s.start_episode(observed(true, 0.2));
  s.record(observed(true, 0.2), 0);  // reached at once: tracking
  s.start_episode(observed(true, 4.0));
  s.record(observed(true, 4.0), 0);  // the new episode has not reached r* yet
  EXPECT_EQ(s.count(EpisodePhase::Tracking, 0), 1);
  EXPECT_EQ(s.count(EpisodePhase::Approach, 0), 1);
  EXPECT_DOUBLE_EQ(s.share(EpisodePhase::Lost, 0), 0.0);  // no lost decisions: share 0, not NaN
}

}  // namespace
}  // namespace avt
