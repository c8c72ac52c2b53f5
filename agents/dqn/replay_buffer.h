#pragma once
// Experience replay that stores every camera frame once (uint8, planar), not every stacked
// copy: a transition is (frames j-k+1..j, action, reward, terminal, frames j-k+2..j+1) and the
// stacks are assembled at sampling time. At an episode's start a stack repeats the episode's
// first frame, as FrameHistory does when acting, so training and acting see the same states.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "agents/dqn/frame_encoder.h"
#include "agents/dqn/network_spec.h"
#include "agents/dqn/sum_tree.h"

namespace avt {

// A sampled minibatch, laid out as the networks take it.
struct ReplayBatch {
  int size = 0;                            // transitions
  std::vector<std::uint8_t> states;        // size x spec.state_bytes()
  std::vector<std::uint8_t> next_states;   // size x spec.state_bytes()
  std::vector<std::int64_t> actions;       // size, 0..10
  std::vector<float> rewards;              // size, the (n-step) discounted return R of the transition
  std::vector<float> terminal;             // size, 1 when the episode was terminated within it (no bootstrap)
  std::vector<float> discounts;            // size, gamma^k of the bootstrap after k steps (empty: the learner's gamma)
  std::vector<float> weights;              // size, importance-sampling weights (empty: all 1)
  std::vector<std::uint64_t> ids;          // size, which transitions (for update_priorities)
  // With ReplayOptions' floats (else empty): the floats stored with the state's newest frame
  // and the next state's, and those stored with the step.
  std::vector<float> frame_floats;         // size x options.frame_floats
  std::vector<float> next_frame_floats;    // size x options.frame_floats
  std::vector<float> action_floats;        // size x options.action_floats
};

// How transitions are formed and drawn.
struct ReplayOptions {
  int n_step = 1;              // steps summed into each return (1: the one-step TD target)
  double gamma = 0.99;         // unitless, discount of the n-step return
  bool prioritized = false;    // draw in proportion to |TD error|^alpha (Schaul et al. 2016)
  double alpha = 0.6;          // unitless, priority exponent
  double priority_eps = 1e-3;  // added to |TD error| so no transition starves
  int frame_floats = 0;        // floats kept with each frame (a training critic's privileged state)
  int action_floats = 0;       // floats kept with each step (a continuous action)
};

class ReplayBuffer {
 public:
  // `capacity` frames; an episode of L steps takes L + 1 (its final frame too).
  ReplayBuffer(const NetworkSpec& spec, std::size_t capacity, const ReplayOptions& options = {});

  // The first observation of an episode, with its options.frame_floats floats (or nullptr
  // when there are none).
  void begin_episode(const Frame& first, const float* floats = nullptr);
  // The step taken from the last frame: its action and reward, whether it terminated the
  // episode (a truncation is not terminal: its next state is bootstrapped), and the next frame.
  // A continuous action is recorded as action 0 with its options.action_floats floats;
  // `next_floats` go with the next frame.
  void add_step(int action, float reward, bool terminated, const Frame& next, const float* action_floats = nullptr,
                const float* next_floats = nullptr);

  // Transitions that can be sampled now.
  std::size_t size() const { return transitions_; }
  std::size_t capacity() const { return capacity_; }
  // Bytes held: frames plus per-frame bookkeeping.
  std::size_t memory_bytes() const;
  // A minibatch (with replacement): uniform over the stored transitions, or in proportion to
  // their priorities with importance weights (N P(i))^-beta / max. Requires size() > 0.
  void sample(int batch, std::mt19937_64& rng, ReplayBatch& out, double beta = 0.4) const;
  // New priorities from the sampled transitions' TD errors (prioritized replay only).
  void update_priorities(const std::vector<std::uint64_t>& ids, const std::vector<float>& td_errors);

 private:
  // Per stored frame: where it sits in its episode and the step taken from it.
  struct Slot {
    std::int32_t episode_step = 0;  // steps since the episode's first frame
    std::int8_t action = -1;        // action taken from this frame (-1: none yet / final frame)
    std::uint8_t terminated = 0;    // 1 when that action ended the episode by termination
    float reward = 0;               // reward of that action
  };
  void push_frame(const Frame& frame, std::int32_t episode_step, const float* floats);
  // Copies `count` floats per slot of slot `id` from `ring` into `out`.
  void copy_floats(const std::vector<float>& ring, int count, std::uint64_t id, float* out) const;
  bool sampleable(std::uint64_t id) const;
  // Copies the k-frame stack ending at frame `id` into `out`.
  void copy_stack(std::uint64_t id, std::uint8_t* out) const;
  std::uint64_t oldest_id() const { return written_ > capacity_ ? written_ - capacity_ : 0; }
  // The frame id of ring index `index` (the one still stored).
  std::uint64_t id_of_index(std::size_t index) const;
  // A sampleable transition id: uniform, or by priority mass when prioritized.
  std::uint64_t draw(std::mt19937_64& rng, int stratum, int strata) const;

  NetworkSpec spec_;
  std::size_t capacity_;
  std::size_t frame_bytes_;
  std::vector<std::uint8_t> frames_;  // capacity x frame_bytes, ring
  std::vector<Slot> slots_;           // capacity, ring (same index as frames_)
  std::vector<float> frame_floats_;   // capacity x options.frame_floats, ring
  std::vector<float> action_floats_;  // capacity x options.action_floats, ring (the step taken from the slot)
  std::uint64_t written_ = 0;         // frames pushed since construction (ids 0..written_-1)
  std::size_t transitions_ = 0;       // slots holding a recorded step
  ReplayOptions options_;
  std::optional<SumTree> priorities_; // |delta|^alpha per slot (prioritized replay)
  double max_priority_ = 1.0;         // largest |delta|^alpha seen: what new transitions get
};

}  // namespace avt
