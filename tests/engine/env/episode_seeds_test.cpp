#include "engine/env/episode_seeds.h"

#include <gtest/gtest.h>

#include <set>

namespace avt {
namespace {

// The protocol formulas are the ones every committed table was made with: base * 1000003 +
// offset + index.
TEST(EpisodeSeeds, ProtocolSeedsKeepTheirCommittedValues) {
  EXPECT_EQ(evaluation_seed(0, 2, 5), 2005u);
  EXPECT_EQ(evaluation_seed(900001, 1, 3), 900001ull * 1000003ull + 1003ull);
  EXPECT_EQ(protocol_seed(7, kTrainingSeedOffset, 42), 7ull * 1000003ull + 100042ull);
  EXPECT_EQ(protocol_seed(7, kWarmupSeedOffset, 0), 7ull * 1000003ull + 600000ull);
  EXPECT_NE(evaluation_seed(1, 0, 0), evaluation_seed(0, 0, 0));
  EXPECT_NE(evaluation_seed(0, 1, 0), evaluation_seed(0, 0, 1));
}

TEST(EpisodeSeeds, AStreamStartsAtItsSeedAndVectorEnvironmentsAtSeedPlusI) {
  EXPECT_EQ(stream_seed(5, 0), 5u);
  EXPECT_EQ(vector_env_seed(5, 3), 8u);
  // The later episodes of the four streams of a vector reset with 5 are all distinct, and none
  // is another stream's first episode.
  std::set<std::uint64_t> seen;
  for (int env = 0; env < 4; ++env)
    for (std::uint64_t k = 0; k < 50; ++k) seen.insert(stream_seed(vector_env_seed(5, env), k));
  EXPECT_EQ(seen.size(), 4u * 50u);
}

}  // namespace
}  // namespace avt
