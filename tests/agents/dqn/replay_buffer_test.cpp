// The replay buffer: frames stored once, stacks assembled at sampling time, wrap-around.
#include "agents/dqn/replay_buffer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace avt {
namespace {

// A small spec: 32x32 colour frames (3 planes), states of 3 frames.
NetworkSpec tiny_spec() {
  NetworkSpec spec;
  spec.input = QInput::Color;
  spec.resolution_px = 32;
  spec.history = 3;
  return spec;
}

// A frame whose every byte is `tag`, so a stack says which frames it holds.
Frame tagged(const NetworkSpec& spec, int tag) { return Frame(spec.frame_bytes(), static_cast<std::uint8_t>(tag)); }

// The tags of the k frames of state `b` in `states`.
std::vector<int> tags_of(const std::vector<std::uint8_t>& states, int b, const NetworkSpec& spec) {
  std::vector<int> tags;
  for (int f = 0; f < spec.history; ++f) tags.push_back(states[b * spec.state_bytes() + f * spec.frame_bytes()]);
  return tags;
}

// One episode of `steps` steps with frames tagged first_tag, first_tag + 1, ...
void add_episode(ReplayBuffer& replay, const NetworkSpec& spec, int first_tag, int steps, bool terminated) {
  replay.begin_episode(tagged(spec, first_tag));
  for (int s = 1; s <= steps; ++s)
    replay.add_step(s % 11, static_cast<float>(first_tag + s), terminated && s == steps, tagged(spec, first_tag + s));
}

TEST(ReplayBuffer, StoresEachFrameOnceNotEveryStackedCopy) {
  const NetworkSpec spec = tiny_spec();
  const ReplayBuffer replay(spec, 1000);
  // Frames plus 8 bytes of bookkeeping each; a stacked-copy design would need history x 2 as much.
  EXPECT_LE(replay.memory_bytes(), 1000u * (spec.frame_bytes() + 16));
  EXPECT_GE(replay.memory_bytes(), 1000u * spec.frame_bytes());
  EXPECT_LT(replay.memory_bytes(), 1000u * spec.state_bytes());
  // At the default 64x64 RGB-D a frame is 16 KiB, so the paper's 50,000 frames take about 820 MB.
  const NetworkSpec rgbd;
  EXPECT_NEAR(ReplayBuffer(rgbd, 5000).memory_bytes() / 5000.0, 64 * 64 * 4, 16);
}

TEST(ReplayBuffer, StacksRepeatTheFirstFrameAtAnEpisodesStart) {
  const NetworkSpec spec = tiny_spec();
  ReplayBuffer replay(spec, 100);
  add_episode(replay, spec, 10, 4, true);  // frames 10..14, transitions from 10..13
  EXPECT_EQ(replay.size(), 4u);
  std::mt19937_64 rng(3);
  ReplayBatch batch;
  std::set<std::vector<int>> seen;
  for (int i = 0; i < 20; ++i) {
    replay.sample(8, rng, batch);
    for (int b = 0; b < batch.size; ++b) {
      const std::vector<int> s = tags_of(batch.states, b, spec), next = tags_of(batch.next_states, b, spec);
      seen.insert(s);
      // The next state is the state shifted by one frame; the reward and terminal match the step.
      EXPECT_EQ(next[2], s[2] + 1);
      EXPECT_EQ(next[0], std::max(10, s[2] + 1 - 2));
      EXPECT_FLOAT_EQ(batch.rewards[b], static_cast<float>(s[2] + 1));
      EXPECT_EQ(batch.actions[b], (s[2] + 1 - 10) % 11);
      EXPECT_EQ(batch.terminal[b], s[2] == 13 ? 1.0f : 0.0f);
    }
  }
  const std::set<std::vector<int>> expected = {{10, 10, 10}, {10, 10, 11}, {10, 11, 12}, {11, 12, 13}};
  EXPECT_EQ(seen, expected);
}

TEST(ReplayBuffer, SamplesNeverMixEpisodesOrUseTheFinalFrameAsAState) {
  const NetworkSpec spec = tiny_spec();
  ReplayBuffer replay(spec, 100);
  add_episode(replay, spec, 10, 3, false);  // truncated: its last state is bootstrapped, not terminal
  add_episode(replay, spec, 50, 3, true);
  std::mt19937_64 rng(5);
  ReplayBatch batch;
  replay.sample(200, rng, batch);
  for (int b = 0; b < batch.size; ++b) {
    const std::vector<int> s = tags_of(batch.states, b, spec);
    for (int tag : s) EXPECT_EQ(tag >= 50, s[2] >= 50) << "a stack crosses episodes";
    EXPECT_NE(s[2], 13) << "the final frame of an episode has no step";
    EXPECT_NE(s[2], 53);
    if (s[2] == 12) {
      EXPECT_EQ(batch.terminal[b], 0.0f) << "truncation is not termination";
    }
  }
}

TEST(ReplayBuffer, WrapAroundDropsTheOldestFramesAndTheirSteps) {
  const NetworkSpec spec = tiny_spec();
  ReplayBuffer replay(spec, 10);
  add_episode(replay, spec, 0, 20, false);  // 21 frames into a ring of 10: frames 11..20 remain
  EXPECT_EQ(replay.size(), 9u);            // frames 11..19 still have their step
  std::mt19937_64 rng(7);
  ReplayBatch batch;
  replay.sample(300, rng, batch);
  std::set<int> newest;
  for (int b = 0; b < batch.size; ++b) {
    const std::vector<int> s = tags_of(batch.states, b, spec);
    // Every frame of a sampled stack is still in the ring (a stack reaching past it is never drawn).
    for (int tag : s) EXPECT_GE(tag, 11);
    EXPECT_EQ(s, (std::vector<int>{s[2] - 2, s[2] - 1, s[2]}));
    newest.insert(s[2]);
  }
  // 13..19 can be drawn (11 and 12 need overwritten frames 9, 10 in their stacks).
  EXPECT_EQ(newest, (std::set<int>{13, 14, 15, 16, 17, 18, 19}));
}

TEST(ReplayBuffer, NStepReturnsSumDiscountedRewardsUntilTheEpisodeEnds) {
  const NetworkSpec spec = tiny_spec();
  ReplayBuffer replay(spec, 100, ReplayOptions{3, 0.5});
  add_episode(replay, spec, 10, 4, true);  // frames 10..14; the step from frame 10 + k earns 11 + k
  std::mt19937_64 rng(5);
  ReplayBatch batch;
  std::set<int> seen;
  for (int i = 0; i < 20; ++i) {
    replay.sample(8, rng, batch);
    for (int b = 0; b < batch.size; ++b) {
      const int from = tags_of(batch.states, b, spec).back();  // the frame the transition leaves
      const int k = std::min(3, 14 - from);                     // steps left before the termination
      double expected = 0;
      for (int j = 0; j < k; ++j) expected += std::pow(0.5, j) * (from + 1 + j);
      EXPECT_NEAR(batch.rewards[b], expected, 1e-4) << from;
      EXPECT_NEAR(batch.discounts[b], std::pow(0.5, k), 1e-6) << from;
      EXPECT_EQ(tags_of(batch.next_states, b, spec).back(), from + k) << from;
      EXPECT_EQ(batch.terminal[b], from + k == 14 ? 1.0f : 0.0f) << from;
      seen.insert(from);
    }
  }
  EXPECT_EQ(seen, (std::set<int>{10, 11, 12, 13}));
}

TEST(ReplayBuffer, NStepReturnsBootstrapAtATruncatedEpisodesLastFrame) {
  const NetworkSpec spec = tiny_spec();
  ReplayBuffer replay(spec, 100, ReplayOptions{5, 0.9});
  add_episode(replay, spec, 30, 2, false);  // truncated after 2 steps: frames 30..32
  add_episode(replay, spec, 50, 3, true);   // the next episode never leaks into the first one's returns
  std::mt19937_64 rng(6);
  ReplayBatch batch;
  for (int i = 0; i < 20; ++i) {
    replay.sample(8, rng, batch);
    for (int b = 0; b < batch.size; ++b) {
      const int from = tags_of(batch.states, b, spec).back();
      if (from >= 50) continue;
      EXPECT_EQ(tags_of(batch.next_states, b, spec).back(), 32) << from;
      EXPECT_EQ(batch.terminal[b], 0.0f);
      EXPECT_NEAR(batch.discounts[b], std::pow(0.9, 32 - from), 1e-6);
    }
  }
}

TEST(ReplayBuffer, PrioritizedDrawsFollowThePrioritiesWithImportanceWeights) {
  const NetworkSpec spec = tiny_spec();
  ReplayBuffer replay(spec, 100, ReplayOptions{1, 0.99, true, 1.0, 0.0});
  add_episode(replay, spec, 10, 2, true);  // two transitions, leaving frames 10 and 11
  std::mt19937_64 rng(7);
  ReplayBatch batch;
  // Priorities 3 : 1 (alpha 1): the first is drawn three times as often.
  replay.sample(2, rng, batch);
  std::vector<std::uint64_t> ids = batch.ids;
  std::vector<float> errors;
  for (int b = 0; b < batch.size; ++b) errors.push_back(tags_of(batch.states, b, spec).back() == 10 ? 3.0f : 1.0f);
  replay.update_priorities(ids, errors);
  int first = 0, draws = 0, mixed_batches = 0;
  for (int i = 0; i < 2000; ++i) {
    replay.sample(4, rng, batch, 1.0);
    float weight_first = 0, weight_second = 0;
    for (int b = 0; b < batch.size; ++b, ++draws) {
      const bool is_first = tags_of(batch.states, b, spec).back() == 10;
      first += is_first;
      (is_first ? weight_first : weight_second) = batch.weights[b];
    }
    // beta = 1 undoes the bias: weights (N P)^-1 relative to the batch's largest, 1/3 and 1.
    if (weight_first > 0 && weight_second > 0) {
      ++mixed_batches;
      EXPECT_NEAR(weight_first, 1.0f / 3.0f, 1e-4);
      EXPECT_NEAR(weight_second, 1.0f, 1e-4);
    }
  }
  EXPECT_NEAR(static_cast<double>(first) / draws, 0.75, 0.03);
  EXPECT_GT(mixed_batches, 100);
}

TEST(ReplayBuffer, CarriesEachFramesAndEachStepsFloatsWithTheirTransition) {
  // The recurrent TD3's replay: a privileged state with every frame, a continuous action with
  // every step, sampled with the transition they belong to.
  const NetworkSpec spec = tiny_spec();
  ReplayOptions options;
  options.frame_floats = 2;
  options.action_floats = 3;
  ReplayBuffer replay(spec, 100, options);
  const float first[2] = {0.0f, 0.5f};
  replay.begin_episode(tagged(spec, 0), first);
  for (int s = 1; s <= 20; ++s) {
    const float action[3] = {0.1f * s, -0.1f * s, 1.0f};
    const float state[2] = {static_cast<float>(s), s + 0.5f};
    replay.add_step(0, 0.0f, s == 20, tagged(spec, s), action, state);
  }
  std::mt19937_64 rng(1);
  ReplayBatch batch;
  replay.sample(64, rng, batch);
  ASSERT_EQ(batch.frame_floats.size(), 128u);
  ASSERT_EQ(batch.action_floats.size(), 192u);
  for (int b = 0; b < batch.size; ++b) {
    // The state's newest frame is tagged with its step: its floats, the next frame's and the
    // step's action all follow from it.
    const int step = batch.states[b * spec.state_bytes() + (spec.history - 1) * spec.frame_bytes()];
    EXPECT_FLOAT_EQ(batch.frame_floats[2 * b], static_cast<float>(step));
    EXPECT_FLOAT_EQ(batch.frame_floats[2 * b + 1], step + 0.5f);
    EXPECT_FLOAT_EQ(batch.next_frame_floats[2 * b], static_cast<float>(step + 1));
    EXPECT_FLOAT_EQ(batch.action_floats[3 * b], 0.1f * (step + 1));
    EXPECT_FLOAT_EQ(batch.action_floats[3 * b + 1], -0.1f * (step + 1));
    EXPECT_FLOAT_EQ(batch.action_floats[3 * b + 2], 1.0f);
  }
}

}  // namespace
}  // namespace avt
