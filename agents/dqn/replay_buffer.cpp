#include "agents/dqn/replay_buffer.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>

namespace avt {

ReplayBuffer::ReplayBuffer(const NetworkSpec& spec, std::size_t capacity, const ReplayOptions& options)
    : spec_(spec),
      capacity_(capacity),
      frame_bytes_(spec.frame_bytes()),
      frames_(capacity * frame_bytes_),
      slots_(capacity),
      frame_floats_(capacity * static_cast<std::size_t>(options.frame_floats)),
      action_floats_(capacity * static_cast<std::size_t>(options.action_floats)),
      options_(options) {
  assert(capacity_ >= 2 && options_.n_step >= 1);
  if (options_.prioritized) priorities_.emplace(capacity_);
}

std::size_t ReplayBuffer::memory_bytes() const {
  return frames_.size() * sizeof(std::uint8_t) + slots_.size() * sizeof(Slot) +
         (frame_floats_.size() + action_floats_.size()) * sizeof(float);
}

void ReplayBuffer::push_frame(const Frame& frame, std::int32_t episode_step, const float* floats) {
  assert(frame.size() == frame_bytes_);
  const std::size_t index = written_ % capacity_;
  // The overwritten frame's step (if any) leaves the buffer with it.
  if (written_ >= capacity_ && slots_[index].action >= 0) --transitions_;
  if (priorities_) priorities_->set(index, 0);
  std::memcpy(&frames_[index * frame_bytes_], frame.data(), frame_bytes_);
  slots_[index] = Slot{episode_step, -1, 0, 0.0f};
  const std::size_t count = static_cast<std::size_t>(options_.frame_floats);
  if (count > 0) {
    assert(floats);
    std::copy(floats, floats + count, frame_floats_.begin() + static_cast<std::ptrdiff_t>(index * count));
  }
  ++written_;
}

void ReplayBuffer::begin_episode(const Frame& first, const float* floats) { push_frame(first, 0, floats); }

void ReplayBuffer::copy_floats(const std::vector<float>& ring, int count, std::uint64_t id, float* out) const {
  const auto begin = ring.begin() + static_cast<std::ptrdiff_t>((id % capacity_) * static_cast<std::size_t>(count));
  std::copy(begin, begin + count, out);
}

void ReplayBuffer::add_step(int action, float reward, bool terminated, const Frame& next, const float* action_floats,
                            const float* next_floats) {
  assert(written_ > 0 && action >= 0 && action < spec_.actions);
  Slot& last = slots_[(written_ - 1) % capacity_];
  assert(last.action < 0);  // one step per frame
  last.action = static_cast<std::int8_t>(action);
  last.reward = reward;
  last.terminated = terminated ? 1 : 0;
  ++transitions_;
  // A new transition is drawn at least once soon: it gets the largest priority so far.
  if (priorities_) priorities_->set((written_ - 1) % capacity_, max_priority_);
  const std::size_t count = static_cast<std::size_t>(options_.action_floats);
  if (count > 0) {
    assert(action_floats);
    std::copy(action_floats, action_floats + count,
              action_floats_.begin() + static_cast<std::ptrdiff_t>(((written_ - 1) % capacity_) * count));
  }
  push_frame(next, last.episode_step + 1, next_floats);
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

std::uint64_t ReplayBuffer::id_of_index(std::size_t index) const {
  const std::uint64_t oldest = oldest_id();
  return oldest + (index + capacity_ - oldest % capacity_) % capacity_;
}

std::uint64_t ReplayBuffer::draw(std::mt19937_64& rng, int stratum, int strata) const {
  std::uniform_int_distribution<std::uint64_t> pick(oldest_id(), written_ - 1);
  // Prioritized: one draw per equal slice of the priority mass (stratified); a slot whose
  // stack reaches overwritten frames is redrawn, as in the uniform case.
  for (int attempt = 0; priorities_ && attempt < 16; ++attempt) {
    std::uniform_real_distribution<double> within(0.0, 1.0);
    const double slice = priorities_->total() / strata;
    const double mass = (attempt == 0 ? stratum + within(rng) : within(rng) * strata) * slice;
    const std::uint64_t id = id_of_index(priorities_->find(mass));
    if (id < written_ && sampleable(id)) return id;
  }
  // Rejection keeps the draw uniform over sampleable transitions (few frames are not).
  std::uint64_t id = pick(rng);
  while (!sampleable(id)) id = pick(rng);
  return id;
}

void ReplayBuffer::sample(int batch, std::mt19937_64& rng, ReplayBatch& out, double beta) const {
  assert(transitions_ > 0 && batch > 0);
  const std::size_t state_bytes = spec_.state_bytes();
  out.size = batch;
  out.states.resize(batch * state_bytes);
  out.next_states.resize(batch * state_bytes);
  out.actions.resize(batch);
  out.rewards.resize(batch);
  out.terminal.resize(batch);
  out.discounts.resize(batch);
  out.ids.resize(batch);
  out.weights.assign(priorities_ ? batch : 0, 1.0f);
  const int frame_floats = options_.frame_floats, action_floats = options_.action_floats;
  out.frame_floats.resize(static_cast<std::size_t>(batch * frame_floats));
  out.next_frame_floats.resize(static_cast<std::size_t>(batch * frame_floats));
  out.action_floats.resize(static_cast<std::size_t>(batch * action_floats));
  double max_weight = 0;
  for (int b = 0; b < batch; ++b) {
    const std::uint64_t id = draw(rng, b, batch);
    // The n-step return: rewards until n steps, a termination, or the episode's last frame.
    double ret = 0, discount = 1;
    bool terminated = false;
    std::uint64_t end = id;
    for (int k = 0; k < options_.n_step; ++k) {
      const Slot& step = slots_[(id + k) % capacity_];
      ret += discount * step.reward;
      discount *= options_.gamma;
      end = id + k + 1;
      if (step.terminated) {
        terminated = true;
        break;
      }
      if (end >= written_ || slots_[end % capacity_].action < 0) break;  // no step taken from `end` yet
    }
    copy_stack(id, &out.states[b * state_bytes]);
    copy_stack(end, &out.next_states[b * state_bytes]);
    out.actions[b] = slots_[id % capacity_].action;
    out.rewards[b] = static_cast<float>(ret);
    out.terminal[b] = terminated ? 1.0f : 0.0f;
    out.discounts[b] = static_cast<float>(discount);
    out.ids[b] = id;
    copy_floats(frame_floats_, frame_floats, id, out.frame_floats.data() + b * frame_floats);
    copy_floats(frame_floats_, frame_floats, end, out.next_frame_floats.data() + b * frame_floats);
    copy_floats(action_floats_, action_floats, id, out.action_floats.data() + b * action_floats);
    if (priorities_) {
      const double probability = priorities_->get(id % capacity_) / priorities_->total();
      out.weights[b] = static_cast<float>(std::pow(static_cast<double>(transitions_) * probability, -beta));
      max_weight = std::max(max_weight, static_cast<double>(out.weights[b]));
    }
  }
  for (float& w : out.weights) w = static_cast<float>(w / max_weight);
}

void ReplayBuffer::update_priorities(const std::vector<std::uint64_t>& ids, const std::vector<float>& td_errors) {
  if (!priorities_) return;
  assert(ids.size() == td_errors.size());
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (ids[i] < oldest_id()) continue;  // overwritten since it was drawn
    const double priority = std::pow(std::abs(td_errors[i]) + options_.priority_eps, options_.alpha);
    priorities_->set(ids[i] % capacity_, priority);
    max_priority_ = std::max(max_priority_, priority);
  }
}

}  // namespace avt
