#pragma once
// A trained Q-network for acting, studies and benchmarks, without LibTorch in this header.
// Files are model files or training checkpoints of avt train (checkpoint_file.h); both hold
// the "online" network and the NetworkSpec that built it.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <vector>

#include "agents/agent.h"
#include "agents/dqn/network_spec.h"

namespace avt {

class QModel {
 public:
  // A freshly initialised network (benchmarks, tests).
  explicit QModel(const NetworkSpec& spec, std::uint64_t seed = 0);
  // Throws InputError naming `file` when it is missing, corrupt or of another shape.
  static std::unique_ptr<QModel> load(const std::filesystem::path& file);
  ~QModel();
  QModel(const QModel&) = delete;
  QModel& operator=(const QModel&) = delete;

  const NetworkSpec& spec() const;
  // The scene the file says it was trained in (model_requirements.h); empty for a fresh network.
  const AgentRequirements& trained_for() const;
  // Trainable weights (for reports and the benchmark).
  long parameter_count() const;
  // Q(s, a) for n states of spec().state_bytes() bytes each -> n x 11 values (row-major).
  // Inference mode: no dropout, batch-norm running statistics, no gradients.
  std::vector<float> q_values(const std::uint8_t* states, int n = 1) const;
  // Writes a model file (the online network only) with `info` in its header.
  void save(const std::filesystem::path& file, const nlohmann::json& info) const;

 private:
  struct Impl;
  explicit QModel(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Index of the largest value (the first one on ties): the greedy action.
int greedy_action(const float* q_values, int actions);

}  // namespace avt
