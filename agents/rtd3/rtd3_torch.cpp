// The recurrent TD3's numerics (Fujimoto, van Hoof and Meger 2018): clipped double-Q targets
// from Polyak-averaged critics, smoothing noise on the bootstrap action, an actor step every
// policy_delay critic steps. Two choices of our own, for CPU cost:
// - the critics read the privileged state (asymmetric actor-critic, Pinto et al. 2018), so
//   only the actor pays for images;
// - the bootstrap action comes from the online actor on the next window (as SAC does), not
//   from a target actor, so one encoder pass serves both the target and the actor's loss.
#include "agents/rtd3/rtd3_torch.h"

#include "agents/dqn/q_network.h"
#include "agents/dqn/torch_runtime.h"
#include "agents/rtd3/recurrent_actor.h"

namespace avt {

namespace {

// n x (window * 4) x H x W floats in [0, 1] from stored uint8 states.
torch::Tensor window_tensor(const std::uint8_t* states, int n, const ActorSpec& spec) {
  return states_to_tensor(states, n, spec.frame_spec());
}

// n x 4 x H x W floats in [0, 1]: the newest frame of each stored window, converted alone.
torch::Tensor newest_frame(const std::uint8_t* states, int n, const ActorSpec& spec) {
  const torch::Tensor bytes = torch::from_blob(const_cast<std::uint8_t*>(states),
                                               {n, spec.window * 4, spec.resolution_px, spec.resolution_px}, torch::kUInt8);
  return bytes.narrow(1, (spec.window - 1) * 4, 4).to(torch::kFloat32).div_(255.0);
}

// A (rows x columns) float tensor owning a copy of `values`.
torch::Tensor matrix_tensor(const std::vector<float>& values, std::int64_t rows, std::int64_t columns) {
  return torch::from_blob(const_cast<float*>(values.data()), {rows, columns}, torch::kFloat32).clone();
}

std::vector<float> to_vector(const torch::Tensor& t) {
  const torch::Tensor c = t.contiguous();
  return std::vector<float>(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
}

std::vector<float> forward_actions(const RecurrentActorPtr& actor, const std::uint8_t* states, int n,
                                   const float* previous, const ActorSpec& spec) {
  torch::InferenceMode inference;
  const torch::Tensor last = previous ? torch::from_blob(const_cast<float*>(previous), {n, spec.action_size}, torch::kFloat32)
                                      : torch::zeros({n, spec.action_size});
  return to_vector(actor->forward(window_tensor(states, n, spec), last));
}

class ActorTorch : public ActorBackend {
 public:
  ActorTorch(const ActorSpec& spec, std::optional<std::uint64_t> seed) : spec_(spec) {
    ensure_torch_runtime();
    if (seed) torch::manual_seed(*seed);
    actor_ = std::make_shared<RecurrentActorImpl>(spec);
    actor_->eval();
  }
  long parameter_count() const override {
    long count = 0;
    for (const torch::Tensor& p : actor_->parameters()) count += p.numel();
    return count;
  }
  std::vector<float> actions(const std::uint8_t* states, int n, const float* previous) const override {
    return forward_actions(actor_, states, n, previous, spec_);
  }
  std::string serialize() const override { return serialize_network(actor_); }
  void load(const std::string& bytes, const std::string& file, const std::string& section) override {
    load_network(actor_, bytes, file, section);
  }

 private:
  ActorSpec spec_;
  RecurrentActorPtr actor_;
};

class Rtd3Torch : public Rtd3Backend {
 public:
  Rtd3Torch(const ActorSpec& spec, const Rtd3Config& config, std::uint64_t seed) : spec_(spec), config_(config) {
    ensure_torch_runtime();
    torch::manual_seed(seed);
    actor_ = std::make_shared<RecurrentActorImpl>(spec);
    critic_ = std::make_shared<TwinCriticImpl>(config.critic_state_size, spec.action_size);
    critic_target_ = std::make_shared<TwinCriticImpl>(config.critic_state_size, spec.action_size);
    copy_network(critic_, critic_target_);
    actor_adam_ = std::make_unique<torch::optim::Adam>(actor_->parameters(),
                                                       torch::optim::AdamOptions(config.actor_learning_rate));
    critic_adam_ = std::make_unique<torch::optim::Adam>(critic_->parameters(),
                                                        torch::optim::AdamOptions(config.critic_learning_rate));
  }

  std::vector<float> actions(const std::uint8_t* states, int n, const float* previous) const override {
    return forward_actions(actor_, states, n, previous, spec_);
  }

  Rtd3Stats update(const ReplayBatch& batch) override {
    const std::int64_t n = batch.size, a_size = spec_.action_size, s_size = config_.critic_state_size;
    const bool actor_step = ++updates_ % config_.policy_delay == 0;
    // The window and the next one overlap in all but one frame (1-step transitions): encode
    // the window plus the next state's newest frame once, B x (window + 1) x features.
    const torch::Tensor states = window_tensor(batch.states.data(), batch.size, spec_);
    const torch::Tensor frames = torch::cat({states, newest_frame(batch.next_states.data(), batch.size, spec_)}, 1);
    torch::Tensor features;
    {
      // Only an actor step needs the encoder's gradient.
      torch::AutoGradMode grad(actor_step);
      features = actor_->encode(frames);
    }
    // Each frame's floats: the privileged state, then (previous_action) the action that led to it.
    const std::int64_t frame_floats = s_size + (spec_.previous_action ? a_size : 0);
    const torch::Tensor floats = matrix_tensor(batch.frame_floats, n, frame_floats);
    const torch::Tensor next_floats = matrix_tensor(batch.next_frame_floats, n, frame_floats);
    const torch::Tensor s = floats.narrow(1, 0, s_size);
    const torch::Tensor s_next = next_floats.narrow(1, 0, s_size);
    const torch::Tensor a = matrix_tensor(batch.action_floats, n, a_size);
    torch::Tensor previous, next_previous;  // undefined unless the actor reads them
    if (spec_.previous_action) {
      previous = floats.narrow(1, s_size, a_size);
      next_previous = a;
    }
    const torch::Tensor rewards = torch::from_blob(const_cast<float*>(batch.rewards.data()), {n}, torch::kFloat32).clone();
    const torch::Tensor terminal = torch::from_blob(const_cast<float*>(batch.terminal.data()), {n}, torch::kFloat32).clone();

    // Clipped double-Q target with a smoothed bootstrap action (TD3).
    torch::Tensor y;
    {
      torch::NoGradGuard no_grad;
      const torch::Tensor a_next = actor_->act(features.detach().narrow(1, 1, spec_.window), next_previous);
      const torch::Tensor noise = (torch::randn_like(a_next) * config_.target_noise)
                                      .clamp(-config_.target_noise_clip, config_.target_noise_clip);
      const auto [q1_next, q2_next] = critic_target_->forward(s_next, (a_next + noise).clamp(-1.0, 1.0));
      y = rewards + config_.gamma * (1 - terminal) * torch::min(q1_next, q2_next);
    }
    const auto [q1, q2] = critic_->forward(s, a);
    const torch::Tensor critic_loss = torch::mse_loss(q1, y) + torch::mse_loss(q2, y);
    step(*critic_adam_, critic_loss, critic_->parameters());

    Rtd3Stats stats{critic_loss.item<double>(), last_actor_loss_, q1.detach().mean().item<double>(), actor_step};
    if (actor_step) {
      // The deterministic policy gradient through Q1 (the critics' gradients are discarded).
      const torch::Tensor actor_loss =
          -critic_->q1(s, actor_->act(features.narrow(1, 0, spec_.window), previous)).mean();
      step(*actor_adam_, actor_loss, actor_->parameters());
      last_actor_loss_ = stats.actor_loss = actor_loss.item<double>();
    }
    polyak_update();
    return stats;
  }

  std::string serialize(const std::string& section) const override {
    if (section == "actor") return serialize_network(actor_);
    if (section == "critic") return serialize_network(critic_);
    if (section == "critic_target") return serialize_network(critic_target_);
    if (section == "actor_optimizer") return serialize_optimizer(*actor_adam_);
    return serialize_optimizer(*critic_adam_);
  }

  void load(const std::string& section, const std::string& bytes, const std::string& file) override {
    if (section == "actor") return load_network(actor_, bytes, file, section);
    if (section == "critic") return load_network(critic_, bytes, file, section);
    if (section == "critic_target") return load_network(critic_target_, bytes, file, section);
    if (section == "actor_optimizer") return load_optimizer(*actor_adam_, bytes, file, section);
    load_optimizer(*critic_adam_, bytes, file, section);
  }

 private:
  // One Adam step on `loss`: gradients zeroed first, then clipped as configured.
  void step(torch::optim::Adam& adam, const torch::Tensor& loss, std::vector<torch::Tensor> parameters) {
    adam.zero_grad();
    loss.backward();
    if (config_.max_grad_norm > 0) torch::nn::utils::clip_grad_norm_(parameters, config_.max_grad_norm);
    adam.step();
  }
  // theta_target <- tau theta + (1 - tau) theta_target.
  void polyak_update() {
    torch::NoGradGuard no_grad;
    auto target = critic_target_->named_parameters();
    for (const auto& item : critic_->named_parameters())
      target[item.key()].mul_(1 - config_.tau).add_(item.value(), config_.tau);
  }

  ActorSpec spec_;
  Rtd3Config config_;
  RecurrentActorPtr actor_;
  TwinCriticPtr critic_;
  TwinCriticPtr critic_target_;
  std::unique_ptr<torch::optim::Adam> actor_adam_;
  std::unique_ptr<torch::optim::Adam> critic_adam_;
  long updates_ = 0;             // critic steps since construction (the policy delay's clock)
  double last_actor_loss_ = 0;   // of the last actor step, reported between them
};

}  // namespace

std::unique_ptr<ActorBackend> make_actor_torch(const ActorSpec& spec, std::optional<std::uint64_t> seed) {
  return std::make_unique<ActorTorch>(spec, seed);
}

std::unique_ptr<Rtd3Backend> make_rtd3_torch(const ActorSpec& spec, const Rtd3Config& config, std::uint64_t seed) {
  return std::make_unique<Rtd3Torch>(spec, config, seed);
}

}  // namespace avt
