#pragma once
// DQN learning (paper §IV-A): an online and a target Q-network, Adam on the TD error of
// replayed minibatches, and the periodic target update. No LibTorch in this header.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "agents/dqn/network_spec.h"
#include "agents/dqn/replay_buffer.h"

namespace avt {

struct LearnerConfig {
  double gamma = 0.99;          // unitless, reward discount (paper Table 4)
  double learning_rate = 1e-4;  // Adam step size (SNCOAT)
  bool huber_loss = true;       // Huber (Nature DQN's error clipping) instead of the squared error of Eq. 12
  double max_grad_norm = 10.0;  // gradient norm clip (0: off)
  bool double_dqn = false;      // the online network picks a', the target network values it (van Hasselt 2016)
  int augment_shift_px = 0;     // px, random shift of every replayed state, pad and crop (DrQ, Kostrikov 2021); 0: off
};

// What one update measured.
struct UpdateStats {
  double loss = 0;                // mean (importance-weighted) TD loss of the minibatch
  double mean_q = 0;              // mean Q(s, a) of the replayed actions
  std::vector<float> td_errors;   // y - Q(s, a) per transition, for prioritized replay
};

class DqnLearner {
 public:
  DqnLearner(const NetworkSpec& spec, const LearnerConfig& config, std::uint64_t seed);
  ~DqnLearner();
  DqnLearner(const DqnLearner&) = delete;
  DqnLearner& operator=(const DqnLearner&) = delete;

  const NetworkSpec& spec() const { return spec_; }
  // Online-network Q-values (inference mode) for n states: n x 11, row-major.
  std::vector<float> q_values(const std::uint8_t* states, int n = 1) const;
  // One Adam step on the minibatch's TD error (n-step discounts and importance weights when
  // the batch carries them).
  UpdateStats update(const ReplayBatch& batch);
  // theta- <- theta.
  void sync_target();

  // A model file (online network, for dqn:PATH) with `info` in its header, and `trained_for`
  // (agents/dqn/model_requirements.h) as the header's checked field when it is an object.
  void save_model(const std::filesystem::path& file, const nlohmann::json& info,
                  const nlohmann::json& trained_for = nullptr) const;
  // A training checkpoint: both networks, Adam's moments and `state`, written atomically.
  void save_checkpoint(const std::filesystem::path& file, const nlohmann::json& state) const;
  // Restores a training checkpoint of the same network; returns its `state`. InputError on
  // a missing, corrupt or differently shaped file.
  nlohmann::json load_checkpoint(const std::filesystem::path& file);

 private:
  struct Torch;  // networks and optimizer
  NetworkSpec spec_;
  LearnerConfig config_;
  std::unique_ptr<Torch> torch_;
};

}  // namespace avt
