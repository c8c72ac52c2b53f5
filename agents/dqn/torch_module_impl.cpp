// The LibTorch side of agents/dqn/torch_module.h, built into libavt_torch.so. The numerics
// are those of the paper's learner: TD target from the frozen network (Eq. 12), Huber or
// squared loss, Adam, gradient clipping, optional Double DQN and the augmentations of state_augmentation.h.
#include <sstream>

#include "agents/dqn/q_network.h"
#include "agents/dqn/state_augmentation.h"
#include "agents/dqn/td_target.h"
#include "agents/dqn/torch_module.h"
#include "agents/dqn/torch_runtime.h"
#include "agents/rtd3/rtd3_torch.h"
#include "engine/io/input_error.h"

namespace avt {

namespace {

std::vector<float> forward_q_values(const QNetworkPtr& network, const std::uint8_t* states, int n,
                                    const NetworkSpec& spec) {
  torch::InferenceMode inference;
  const torch::Tensor q = network->forward(states_to_tensor(states, n, spec)).contiguous();
  return std::vector<float>(q.data_ptr<float>(), q.data_ptr<float>() + q.numel());
}

class NetworkTorch : public NetworkBackend {
 public:
  NetworkTorch(const NetworkSpec& spec, std::optional<std::uint64_t> seed) : spec_(spec) {
    ensure_torch_runtime();
    if (seed) torch::manual_seed(*seed);
    network_ = make_q_network(spec);
    network_->eval();
  }
  long parameter_count() const override {
    long count = 0;
    for (const torch::Tensor& p : network_->parameters()) count += p.numel();
    return count;
  }
  std::vector<float> q_values(const std::uint8_t* states, int n) const override {
    return forward_q_values(network_, states, n, spec_);
  }
  std::string serialize() const override { return serialize_network(network_); }
  void load(const std::string& bytes, const std::string& file, const std::string& section) override {
    load_network(network_, bytes, file, section);
    network_->eval();
  }

 private:
  NetworkSpec spec_;
  QNetworkPtr network_;
};

// A (B) tensor over a batch vector; clone() so it owns its data.
template <typename T>
torch::Tensor vector_tensor(const std::vector<T>& values, torch::ScalarType type) {
  return torch::from_blob(const_cast<T*>(values.data()), {static_cast<std::int64_t>(values.size())}, type).clone();
}

class LearnerTorch : public LearnerBackend {
 public:
  LearnerTorch(const NetworkSpec& spec, const LearnerConfig& config, std::uint64_t seed)
      : spec_(spec), config_(config) {
    ensure_torch_runtime();
    torch::manual_seed(seed);
    online_ = make_q_network(spec);
    target_ = make_q_network(spec);
    copy_network(online_, target_);
    target_->eval();
    adam_ = std::make_unique<torch::optim::Adam>(online_->parameters(), torch::optim::AdamOptions(config.learning_rate));
  }

  std::vector<float> q_values(const std::uint8_t* states, int n) const override {
    online_->eval();
    return forward_q_values(online_, states, n, spec_);
  }

  UpdateStats update(const ReplayBatch& batch) override {
    online_->train();
    torch::Tensor states = augmented(states_to_tensor(batch.states.data(), batch.size, spec_));
    torch::Tensor next_states = augmented(states_to_tensor(batch.next_states.data(), batch.size, spec_));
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
      const torch::Tensor next_q = target_->forward(next_states);
      torch::Tensor next_q_online;
      if (config_.double_dqn) next_q_online = online_->forward(next_states);
      y = td_targets(vector_tensor(batch.rewards, torch::kFloat32), vector_tensor(batch.terminal, torch::kFloat32),
                     next_q, discounts, next_q_online);
    }
    // Q(s, a) of the replayed actions and one Adam step on the (importance-weighted) TD loss.
    torch::Tensor aux_error;
    const torch::Tensor q = online_outputs(states, batch, aux_error).gather(1, actions.unsqueeze(1)).squeeze(1);
    const torch::Tensor per_sample = config_.huber_loss ? torch::smooth_l1_loss(q, y, torch::Reduction::None)
                                                        : torch::mse_loss(q, y, torch::Reduction::None);
    const torch::Tensor td_loss = batch.weights.empty()
                                      ? per_sample.mean()
                                      : (per_sample * vector_tensor(batch.weights, torch::kFloat32)).mean();
    adam_step(td_loss + config_.aux_weight * aux_error);
    const torch::Tensor td_error = (y - q.detach()).contiguous();
    UpdateStats stats{td_loss.item<double>(), q.mean().item<double>(), {}, aux_error.item<double>()};
    stats.td_errors.assign(td_error.data_ptr<float>(), td_error.data_ptr<float>() + td_error.numel());
    return stats;
  }

  UpdateStats imitate(const ReplayBatch& batch) override {
    // Behaviour cloning: the teacher's action is the class; no target network, no bootstrap.
    online_->train();
    const torch::Tensor states = augmented(states_to_tensor(batch.states.data(), batch.size, spec_));
    const torch::Tensor labels = vector_tensor(batch.actions, torch::kInt64);
    torch::Tensor aux_error;
    const torch::Tensor logits = online_outputs(states, batch, aux_error);
    const torch::Tensor loss = torch::nn::functional::cross_entropy(logits, labels);
    adam_step(loss + config_.aux_weight * aux_error);
    const double agreement = logits.detach().argmax(1).eq(labels).to(torch::kFloat32).mean().item<double>();
    return UpdateStats{loss.item<double>(), agreement, {}, aux_error.item<double>()};
  }

  void sync_target() override { copy_network(online_, target_); }

  std::string serialize(const std::string& section) const override {
    if (section == "online") return serialize_network(online_);
    if (section == "target") return serialize_network(target_);
    return serialize_optimizer(*adam_);
  }

  void load(const std::string& section, const std::string& bytes, const std::string& file) override {
    if (section == "online") return load_network(online_, bytes, file, section);
    if (section == "target") {
      load_network(target_, bytes, file, section);
      target_->eval();
      return;
    }
    load_optimizer(*adam_, bytes, file, "optimizer");
  }

 private:
  // The online network's outputs for training; with an auxiliary head, `aux_error` is its mean
  // squared error against the batch's frame floats (else 0), from the same forward pass.
  torch::Tensor online_outputs(const torch::Tensor& states, const ReplayBatch& batch, torch::Tensor& aux_error) {
    if (spec_.aux_outputs == 0) {
      aux_error = torch::zeros({});
      return online_->forward(states);
    }
    auto [q, aux] = online_->forward_with_aux(states);
    const torch::Tensor wanted = vector_tensor(batch.frame_floats, torch::kFloat32).view({batch.size, spec_.aux_outputs});
    aux_error = torch::mse_loss(aux, wanted);
    return q;
  }
  torch::Tensor augmented(const torch::Tensor& states) const {
    return augment_states(states, spec_, {config_.augment_shift_px, config_.augment_brightness, config_.augment_noise});
  }
  // One Adam step on `loss`, its gradient norm clipped as configured.
  void adam_step(const torch::Tensor& loss) {
    adam_->zero_grad();
    loss.backward();
    if (config_.max_grad_norm > 0) torch::nn::utils::clip_grad_norm_(online_->parameters(), config_.max_grad_norm);
    adam_->step();
  }

  NetworkSpec spec_;
  LearnerConfig config_;
  QNetworkPtr online_;
  QNetworkPtr target_;
  std::unique_ptr<torch::optim::Adam> adam_;
};

class TorchModuleImpl : public TorchModule {
 public:
  std::unique_ptr<NetworkBackend> make_network(const NetworkSpec& spec, std::optional<std::uint64_t> seed) override {
    return std::make_unique<NetworkTorch>(spec, seed);
  }
  std::unique_ptr<LearnerBackend> make_learner(const NetworkSpec& spec, const LearnerConfig& config,
                                               std::uint64_t seed) override {
    return std::make_unique<LearnerTorch>(spec, config, seed);
  }
  std::unique_ptr<ActorBackend> make_actor(const ActorSpec& spec, std::optional<std::uint64_t> seed) override {
    return make_actor_torch(spec, seed);
  }
  std::unique_ptr<Rtd3Backend> make_rtd3_learner(const ActorSpec& spec, const Rtd3Config& config,
                                                 std::uint64_t seed) override {
    return make_rtd3_torch(spec, config, seed);
  }
  void configure_threads(int threads) override { configure_torch_runtime(threads); }
  int threads() const override { return torch_threads(); }
};

}  // namespace

}  // namespace avt

// The module's one entry point, looked up by name (agents/dqn/torch_module.cpp).
extern "C" __attribute__((visibility("default"))) avt::TorchModule* avt_torch_module() {
  static avt::TorchModuleImpl module;
  return &module;
}
