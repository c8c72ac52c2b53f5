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
#include "agents/dqn/torch_module.h"

namespace avt {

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
  // One Adam step of imitation (behaviour cloning): cross-entropy of the outputs, read as
  // logits, against the batch's actions; mean_q is the share already agreeing (torch_module.h).
  UpdateStats imitate(const ReplayBatch& batch);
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
  // Starts from the online network of a model file or checkpoint of the same network spec
  // (fine-tuning): online and target both get its weights, Adam starts fresh. InputError on a
  // missing, corrupt or differently shaped file.
  void initialise_from(const std::filesystem::path& file);

 private:
  NetworkSpec spec_;
  LearnerConfig config_;
  std::unique_ptr<LearnerBackend> torch_;  // networks and optimizer, in the LibTorch module
};

}  // namespace avt
