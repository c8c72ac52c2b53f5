#include "agents/dqn/dqn_learner.h"

#include "agents/dqn/checkpoint_file.h"
#include "engine/io/input_error.h"

namespace avt {

DqnLearner::DqnLearner(const NetworkSpec& spec, const LearnerConfig& config, std::uint64_t seed)
    : spec_(spec), config_(config), torch_(torch_module().make_learner(spec, config, seed)) {}

DqnLearner::~DqnLearner() = default;

std::vector<float> DqnLearner::q_values(const std::uint8_t* states, int n) const { return torch_->q_values(states, n); }

UpdateStats DqnLearner::update(const ReplayBatch& batch) { return torch_->update(batch); }

UpdateStats DqnLearner::imitate(const ReplayBatch& batch) { return torch_->imitate(batch); }

void DqnLearner::sync_target() { torch_->sync_target(); }

void DqnLearner::save_model(const std::filesystem::path& path, const nlohmann::json& info,
                            const nlohmann::json& trained_for) const {
  CheckpointFile file;
  file.header = {{"kind", "model"}, {"network", to_json(spec_)}, {"info", info}};
  if (trained_for.is_object()) file.header["trained_for"] = trained_for;
  file.sections["online"] = torch_->serialize("online");
  write_checkpoint_file(path, file);
}

void DqnLearner::save_checkpoint(const std::filesystem::path& path, const nlohmann::json& state) const {
  CheckpointFile file;
  file.header = {{"kind", "training"}, {"network", to_json(spec_)}, {"state", state}};
  for (const char* section : {"online", "target", "optimizer"}) file.sections[section] = torch_->serialize(section);
  write_checkpoint_file(path, file);
}

nlohmann::json DqnLearner::load_checkpoint(const std::filesystem::path& path) {
  const CheckpointFile file = read_checkpoint_file(path);
  const std::string where = path.string();
  if (file.header.value("kind", "") != "training" || !file.header.contains("state"))
    throw InputError(where, "kind", "is a model file, not a training checkpoint (cannot resume from it)");
  if (file.header.at("network") != to_json(spec_))
    throw InputError(where, "network", "was trained with network " + file.header.at("network").dump() +
                                           ", not the requested " + to_json(spec_).dump());
  for (const char* section : {"online", "target", "optimizer"})
    torch_->load(section, checkpoint_section(file, section, path), where);
  return file.header.at("state");
}

void DqnLearner::initialise_from(const std::filesystem::path& path) {
  const CheckpointFile file = read_checkpoint_file(path);
  const std::string where = path.string();
  if (!file.header.contains("network") || file.header.at("network") != to_json(spec_))
    throw InputError(where, "network", "was trained with network " + file.header.value("network", nlohmann::json()).dump() +
                                           ", not the requested " + to_json(spec_).dump() + " (--init needs the same)");
  torch_->load("online", checkpoint_section(file, "online", path), where);
  torch_->sync_target();
}

}  // namespace avt
