#include "agents/dqn/q_model.h"

#include <nlohmann/json.hpp>

#include "agents/dqn/checkpoint_file.h"
#include "agents/dqn/model_requirements.h"
#include "agents/dqn/torch_module.h"
#include "engine/io/input_error.h"

namespace avt {

struct QModel::Impl {
  NetworkSpec spec;
  AgentRequirements trained_for;  // from the file's header; empty for a fresh network
  std::unique_ptr<NetworkBackend> network;  // in the LibTorch module
};

QModel::QModel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

QModel::QModel(const NetworkSpec& spec, std::uint64_t seed) : impl_(std::make_unique<Impl>()) {
  impl_->spec = spec;
  impl_->network = torch_module().make_network(spec, seed);
}

QModel::~QModel() = default;

std::unique_ptr<QModel> QModel::load(const std::filesystem::path& path) {
  const CheckpointFile file = read_checkpoint_file(path);
  if (!file.header.contains("network"))
    throw InputError(path.string(), "network", "is missing: a recurrent TD3 file (avt train --learner rtd3) loads with rtd3:PATH");
  auto impl = std::make_unique<Impl>();
  impl->spec = network_spec_from_json(file.header.at("network"), path.string());
  impl->trained_for = requirements_from_header(file.header, path.string());
  impl->network = torch_module().make_network(impl->spec, std::nullopt);
  impl->network->load(checkpoint_section(file, "online", path), path.string(), "online");
  return std::unique_ptr<QModel>(new QModel(std::move(impl)));
}

const NetworkSpec& QModel::spec() const { return impl_->spec; }

const AgentRequirements& QModel::trained_for() const { return impl_->trained_for; }

long QModel::parameter_count() const { return impl_->network->parameter_count(); }

std::vector<float> QModel::q_values(const std::uint8_t* states, int n) const {
  return impl_->network->q_values(states, n);
}

void QModel::save(const std::filesystem::path& path, const nlohmann::json& info) const {
  CheckpointFile file;
  file.header = {{"kind", "model"}, {"network", to_json(impl_->spec)}, {"info", info}};
  const nlohmann::json trained_for = to_json(impl_->trained_for);
  if (!trained_for.empty()) file.header["trained_for"] = trained_for;
  file.sections["online"] = impl_->network->serialize();
  write_checkpoint_file(path, file);
}

int greedy_action(const float* q, int actions) {
  int best = 0;
  for (int a = 1; a < actions; ++a)
    if (q[a] > q[best]) best = a;
  return best;
}

}  // namespace avt
