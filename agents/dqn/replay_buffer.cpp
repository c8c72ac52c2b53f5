#include "agents/dqn/replay_buffer.h"

#include <algorithm>
#include <cassert>
#include <cstring>

namespace avt {

ReplayBuffer::ReplayBuffer(const NetworkSpec& spec, std::size_t capacity)
    : spec_(spec),
      capacity_(capacity),
      frame_bytes_(spec.frame_bytes()),
      frames_(capacity * frame_bytes_),
      slots_(capacity) {
  assert(capacity_ >= 2);
}

std::size_t ReplayBuffer::memory_bytes() const {
  return frames_.size() * sizeof(std::uint8_t) + slots_.size() * sizeof(Slot);
}

void ReplayBuffer::push_frame(const Frame& frame, std::int32_t episode_step) {
  assert(frame.size() == frame_bytes_);
  const std::size_t index = written_ % capacity_;
  // The overwritten frame's step (if any) leaves the buffer with it.
  if (written_ >= capacity_ && slots_[index].action >= 0) --transitions_;
  std::memcpy(&frames_[index * frame_bytes_], frame.data(), frame_bytes_);
  slots_[index] = Slot{episode_step, -1, 0, 0.0f};
  ++written_;
}

void ReplayBuffer::begin_episode(const Frame& first) { push_frame(first, 0); }

void ReplayBuffer::add_step(int action, float reward, bool terminated, const Frame& next) {
  assert(written_ > 0 && action >= 0 && action < spec_.actions);
  Slot& last = slots_[(written_ - 1) % capacity_];
  assert(last.action < 0);  // one step per frame
  last.action = static_cast<std::int8_t>(action);
  last.reward = reward;
  last.terminated = terminated ? 1 : 0;
  ++transitions_;
  push_frame(next, last.episode_step + 1);
}

bool ReplayBuffer::sampleable(std::uint64_t id) const {
  const Slot& slot = slots_[id % capacity_];
  if (slot.action < 0) return false;  // final frame of an episode, or the step is not taken yet
  // Every frame of the stack must still be in the ring (not overwritten by newer ones).
  const std::uint64_t back = std::min<std::uint64_t>(spec_.history - 1, slot.episode_step);
  return id - back >= oldest_id();
}

void ReplayBuffer::copy_stack(std::uint64_t id, std::uint8_t* out) const {
  const std::int32_t episode_step = slots_[id % capacity_].episode_step;
  // Oldest first; frames before the episode's start repeat its first frame.
  for (int m = spec_.history - 1; m >= 0; --m) {
    const std::uint64_t source = id - std::min<std::int32_t>(m, episode_step);
    std::memcpy(out, &frames_[(source % capacity_) * frame_bytes_], frame_bytes_);
    out += frame_bytes_;
  }
}

void ReplayBuffer::sample(int batch, std::mt19937_64& rng, ReplayBatch& out) const {
  assert(transitions_ > 0 && batch > 0);
  const std::size_t state_bytes = spec_.state_bytes();
  out.size = batch;
  out.states.resize(batch * state_bytes);
  out.next_states.resize(batch * state_bytes);
  out.actions.resize(batch);
  out.rewards.resize(batch);
  out.terminal.resize(batch);
  std::uniform_int_distribution<std::uint64_t> pick(oldest_id(), written_ - 1);
  for (int b = 0; b < batch; ++b) {
    // Rejection keeps the draw uniform over sampleable transitions (few frames are not).
    std::uint64_t id = pick(rng);
    while (!sampleable(id)) id = pick(rng);
    const Slot& slot = slots_[id % capacity_];
    copy_stack(id, &out.states[b * state_bytes]);
    copy_stack(id + 1, &out.next_states[b * state_bytes]);
    out.actions[b] = slot.action;
    out.rewards[b] = slot.reward;
    out.terminal[b] = slot.terminated ? 1.0f : 0.0f;
  }
}

}  // namespace avt
