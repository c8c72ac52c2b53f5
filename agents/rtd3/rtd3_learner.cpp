#include "agents/rtd3/rtd3_learner.h"

#include "agents/dqn/checkpoint_file.h"
#include "engine/io/input_error.h"

namespace avt {

namespace {
constexpr const char* kTrainingSections[] = {"actor", "critic", "critic_target", "actor_optimizer", "critic_optimizer"};
}

Rtd3Learner::Rtd3Learner(const ActorSpec& spec, const Rtd3Config& config, std::uint64_t seed)
    : spec_(spec), config_(config), torch_(torch_module().make_rtd3_learner(spec, config, seed)) {}

Rtd3Learner::~Rtd3Learner() = default;

std::vector<float> Rtd3Learner::actions(const std::uint8_t* states, int n, const float* previous) const {
  return torch_->actions(states, n, previous);
}

Rtd3Stats Rtd3Learner::update(const ReplayBatch& batch) { return torch_->update(batch); }

void Rtd3Learner::save_model(const std::filesystem::path& path, const nlohmann::json& info,
                             const nlohmann::json& trained_for) const {
  CheckpointFile file;
  file.header = {{"kind", kRtd3ModelKind}, {"actor", to_json(spec_)}, {"info", info}, {"trained_for", trained_for}};
  file.sections["actor"] = torch_->serialize("actor");
  write_checkpoint_file(path, file);
}

void Rtd3Learner::save_checkpoint(const std::filesystem::path& path, const nlohmann::json& state) const {
  CheckpointFile file;
  file.header = {{"kind", kRtd3TrainingKind}, {"actor", to_json(spec_)}, {"state", state}};
  for (const char* section : kTrainingSections) file.sections[section] = torch_->serialize(section);
  write_checkpoint_file(path, file);
}

nlohmann::json Rtd3Learner::load_checkpoint(const std::filesystem::path& path) {
  const CheckpointFile file = read_checkpoint_file(path);
  const std::string where = path.string();
  if (file.header.value("kind", "") != kRtd3TrainingKind || !file.header.contains("state"))
    throw InputError(where, "kind", std::string("is not a recurrent TD3 training checkpoint (") + kRtd3TrainingKind + ")");
  if (file.header.at("actor") != to_json(spec_))
    throw InputError(where, "actor", "was trained with actor " + file.header.at("actor").dump() + ", not the requested " +
                                         to_json(spec_).dump());
  for (const char* section : kTrainingSections) torch_->load(section, checkpoint_section(file, section, path), where);
  return file.header.at("state");
}

}  // namespace avt
