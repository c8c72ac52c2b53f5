#pragma once
// Recurrent TD3 learning (agents/rtd3/README.md): the actor, twin critics and their
// optimizers behind the LibTorch module, and the files they go to. No LibTorch here.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "agents/dqn/torch_module.h"
#include "agents/rtd3/actor_spec.h"

namespace avt {

// The `kind` of an rtd3 model file and of a training checkpoint, in their headers.
inline constexpr const char* kRtd3ModelKind = "rtd3-model";
inline constexpr const char* kRtd3TrainingKind = "rtd3-training";

class Rtd3Learner {
 public:
  Rtd3Learner(const ActorSpec& spec, const Rtd3Config& config, std::uint64_t seed);
  ~Rtd3Learner();
  Rtd3Learner(const Rtd3Learner&) = delete;
  Rtd3Learner& operator=(const Rtd3Learner&) = delete;

  const ActorSpec& spec() const { return spec_; }
  const Rtd3Config& config() const { return config_; }
  // The actor's actions for n windows: n x action_size in [-1, 1]; `previous` as ActorBackend's.
  std::vector<float> actions(const std::uint8_t* states, int n = 1, const float* previous = nullptr) const;
  Rtd3Stats update(const ReplayBatch& batch);

  // A model file (the actor, for rtd3:PATH) with `info` and `trained_for` in its header.
  void save_model(const std::filesystem::path& file, const nlohmann::json& info, const nlohmann::json& trained_for) const;
  // A training checkpoint: every network, both optimizers and `state`, written atomically.
  void save_checkpoint(const std::filesystem::path& file, const nlohmann::json& state) const;
  // Restores a checkpoint of the same actor; returns its `state`. InputError on a missing,
  // corrupt or differently shaped file.
  nlohmann::json load_checkpoint(const std::filesystem::path& file);

 private:
  ActorSpec spec_;
  Rtd3Config config_;
  std::unique_ptr<Rtd3Backend> torch_;
};

}  // namespace avt
