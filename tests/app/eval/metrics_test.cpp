#include "app/eval/metrics.h"

#include <gtest/gtest.h>

#include "app/eval/evaluation.h"
#include "app/eval/perturbation_list.h"
#include "engine/io/input_error.h"

namespace avt {
namespace {

std::vector<EpisodeRow> fixed_rows() {
  return {{"a", 0, 1, 100, -50.0, 200, 1000, true, false, 0},
          {"a", 1, 2, 300, 150.0, 400, 1200, true, false, 2},
          {"b", 0, 3, 1000, 600.0, 300, 800, false, true, 0},
          {"b", 1, 4, 600, 100.0, 100, 1000, true, false, 1}};
}

TEST(Metrics, AelAndAerAreMeansOverEpisodes) {
  const Aggregate a = aggregate(fixed_rows());
  EXPECT_EQ(a.episodes, 4);
  EXPECT_DOUBLE_EQ(a.ael, (100 + 300 + 1000 + 600) / 4.0);
  EXPECT_DOUBLE_EQ(a.aer, (-50 + 150 + 600 + 100) / 4.0);
  EXPECT_DOUBLE_EQ(a.decisions_per_s, 250.0);
  EXPECT_DOUBLE_EQ(a.env_steps_per_s, 1000.0);
  EXPECT_DOUBLE_EQ(a.truncated_share, 0.25);
  // Population std of {100, 300, 1000, 600} around 500.
  EXPECT_NEAR(a.ael_std, std::sqrt((160000 + 40000 + 250000 + 10000) / 4.0), 1e-9);
}

TEST(Metrics, PerTargetGroupsByName) {
  const auto by_target = aggregate_by_target(fixed_rows());
  ASSERT_EQ(by_target.size(), 2u);
  EXPECT_DOUBLE_EQ(by_target.at("a").ael, 200.0);
  EXPECT_DOUBLE_EQ(by_target.at("b").aer, 350.0);
}

TEST(Metrics, EmptyRowsGiveZeros) {
  const Aggregate a = aggregate({});
  EXPECT_EQ(a.episodes, 0);
  EXPECT_EQ(a.ael, 0);
}

TEST(Protocol, EpisodeSeedsAreFixedAndDistinct) {
  EXPECT_EQ(episode_seed(0, 2, 5), 2005u);
  EXPECT_NE(episode_seed(1, 0, 0), episode_seed(0, 0, 0));
  EXPECT_NE(episode_seed(0, 1, 0), episode_seed(0, 0, 1));
}

TEST(Protocol, PerturbationListsParseAndRoundTrip) {
  const PerturbationSpec all = parse_perturbations("noise,delay,blur3");
  EXPECT_TRUE(all.actuator_noise);
  EXPECT_TRUE(all.time_delay);
  EXPECT_EQ(all.blur_level, 3);
  EXPECT_EQ(describe_perturbations(all), "noise+delay+blur3");
  EXPECT_EQ(describe_perturbations(parse_perturbations("none")), "none");
  EXPECT_THROW(parse_perturbations("blur5"), InputError);
  EXPECT_THROW(parse_perturbations("wind"), InputError);
}

}  // namespace
}  // namespace avt
