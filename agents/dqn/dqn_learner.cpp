#include "agents/dqn/dqn_learner.h"

#include <sstream>

#include "agents/dqn/checkpoint_file.h"
#include "agents/dqn/q_network.h"
#include "agents/dqn/td_target.h"
#include "agents/dqn/torch_runtime.h"
#include "engine/io/input_error.h"

namespace avt {

struct DqnLearner::Torch {
  QNetworkPtr online;
  QNetworkPtr target;
  std::unique_ptr<torch::optim::Adam> adam;
};

namespace {

// A (B) tensor over a batch vector; clone() so it owns its data.
template <typename T>
torch::Tensor vector_tensor(const std::vector<T>& values, torch::ScalarType type) {
  return torch::from_blob(const_cast<T*>(values.data()), {static_cast<std::int64_t>(values.size())}, type).clone();
}

}  // namespace

DqnLearner::DqnLearner(const NetworkSpec& spec, const LearnerConfig& config, std::uint64_t seed)
    : spec_(spec), config_(config), torch_(std::make_unique<Torch>()) {
  ensure_torch_runtime();
  torch::manual_seed(seed);
  torch_->online = make_q_network(spec);
  torch_->target = make_q_network(spec);
  copy_network(torch_->online, torch_->target);
  torch_->target->eval();
  torch_->adam = std::make_unique<torch::optim::Adam>(torch_->online->parameters(),
                                                      torch::optim::AdamOptions(config.learning_rate));
}

DqnLearner::~DqnLearner() = default;

std::vector<float> DqnLearner::q_values(const std::uint8_t* states, int n) const {
  torch::InferenceMode inference;
  torch_->online->eval();
  const torch::Tensor q = torch_->online->forward(states_to_tensor(states, n, spec_)).contiguous();
  return std::vector<float>(q.data_ptr<float>(), q.data_ptr<float>() + q.numel());
}

namespace {

// DrQ's random shift: each state is padded by `pad` px (edge pixels repeated) and cropped
// back at a random offset, so the network cannot key on exact pixel positions.
torch::Tensor random_shift(const torch::Tensor& states, int pad) {
  const std::int64_t n = states.size(0), side = states.size(2);
  const torch::Tensor padded = torch::replication_pad2d(states, {pad, pad, pad, pad});
  const torch::Tensor offsets = torch::randint(0, 2 * pad + 1, {n, 2}, torch::kInt64);
  std::vector<torch::Tensor> crops;
  crops.reserve(static_cast<std::size_t>(n));
  for (std::int64_t i = 0; i < n; ++i) {
    const std::int64_t dy = offsets[i][0].item<std::int64_t>(), dx = offsets[i][1].item<std::int64_t>();
    crops.push_back(padded[i].narrow(1, dy, side).narrow(2, dx, side));
  }
  return torch::stack(crops);
}

}  // namespace

UpdateStats DqnLearner::update(const ReplayBatch& batch) {
  Torch& t = *torch_;
  t.online->train();
  torch::Tensor states = states_to_tensor(batch.states.data(), batch.size, spec_);
  torch::Tensor next_states = states_to_tensor(batch.next_states.data(), batch.size, spec_);
  if (config_.augment_shift_px > 0) {
    states = random_shift(states, config_.augment_shift_px);
    next_states = random_shift(next_states, config_.augment_shift_px);
  }
  const torch::Tensor actions = vector_tensor(batch.actions, torch::kInt64);
  // The bootstrap discount per sample: gamma^k of its k-step return, or gamma.
  const torch::Tensor discounts = batch.discounts.empty()
                                      ? torch::full({batch.size}, config_.gamma, torch::kFloat32)
                                      : vector_tensor(batch.discounts, torch::kFloat32);
  // TD target from the frozen network (Eq. 12), outside the graph; Double DQN lets the
  // online network choose the next action.
  torch::Tensor y;
  {
    torch::NoGradGuard no_grad;
    const torch::Tensor next_q = t.target->forward(next_states);
    torch::Tensor next_q_online;
    if (config_.double_dqn) next_q_online = t.online->forward(next_states);
    y = td_targets(vector_tensor(batch.rewards, torch::kFloat32), vector_tensor(batch.terminal, torch::kFloat32),
                   next_q, discounts, next_q_online);
  }
  // Q(s, a) of the replayed actions and one Adam step on the (importance-weighted) TD loss.
  const torch::Tensor q = t.online->forward(states).gather(1, actions.unsqueeze(1)).squeeze(1);
  const torch::Tensor per_sample = config_.huber_loss ? torch::smooth_l1_loss(q, y, torch::Reduction::None)
                                                      : torch::mse_loss(q, y, torch::Reduction::None);
  const torch::Tensor loss = batch.weights.empty() ? per_sample.mean()
                                                   : (per_sample * vector_tensor(batch.weights, torch::kFloat32)).mean();
  t.adam->zero_grad();
  loss.backward();
  if (config_.max_grad_norm > 0) torch::nn::utils::clip_grad_norm_(t.online->parameters(), config_.max_grad_norm);
  t.adam->step();
  const torch::Tensor td_error = (y - q.detach()).contiguous();
  UpdateStats stats{loss.item<double>(), q.mean().item<double>(), {}};
  stats.td_errors.assign(td_error.data_ptr<float>(), td_error.data_ptr<float>() + td_error.numel());
  return stats;
}

void DqnLearner::sync_target() { copy_network(torch_->online, torch_->target); }

void DqnLearner::save_model(const std::filesystem::path& path, const nlohmann::json& info,
                            const nlohmann::json& trained_for) const {
  CheckpointFile file;
  file.header = {{"kind", "model"}, {"network", to_json(spec_)}, {"info", info}};
  if (trained_for.is_object()) file.header["trained_for"] = trained_for;
  file.sections["online"] = serialize_network(torch_->online);
  write_checkpoint_file(path, file);
}

void DqnLearner::save_checkpoint(const std::filesystem::path& path, const nlohmann::json& state) const {
  CheckpointFile file;
  file.header = {{"kind", "training"}, {"network", to_json(spec_)}, {"state", state}};
  file.sections["online"] = serialize_network(torch_->online);
  file.sections["target"] = serialize_network(torch_->target);
  torch::serialize::OutputArchive archive;
  torch_->adam->save(archive);
  std::ostringstream optimizer;
  archive.save_to(optimizer);
  file.sections["optimizer"] = optimizer.str();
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
  load_network(torch_->online, checkpoint_section(file, "online", path), where, "online");
  load_network(torch_->target, checkpoint_section(file, "target", path), where, "target");
  try {
    torch::serialize::InputArchive archive;
    std::istringstream in(checkpoint_section(file, "optimizer", path));
    archive.load_from(in);
    torch_->adam->load(archive);
  } catch (const c10::Error& e) {
    const std::string message = e.what();
    throw InputError(where, "optimizer", "cannot read the optimizer state: " + message.substr(0, message.find('\n')));
  }
  torch_->target->eval();
  return file.header.at("state");
}

}  // namespace avt
