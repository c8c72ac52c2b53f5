#pragma once
// The boundary LibTorch lives behind. Everything that runs a network is in the shared module
// libavt_torch.so (torch_module_impl.cpp and the network files it builds, agents/CMakeLists.txt),
// opened on first use, so a command that never runs a network never pays LibTorch's start-up
// (about 0.7 s and 160 MB, agents/dqn/README.md).
// This header is the module's whole interface and pulls in no LibTorch header.
//
// Failure policy: a module that cannot be found or opened is a runtime error (exit code 1)
// naming the paths tried; $AVT_TORCH_MODULE overrides where it is looked for.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agents/dqn/network_spec.h"
#include "agents/dqn/replay_buffer.h"
#include "agents/rtd3/actor_spec.h"

namespace avt {

struct LearnerConfig {
  double gamma = 0.99;          // unitless, reward discount (paper Table 4)
  double learning_rate = 1e-4;  // Adam step size (SNCOAT)
  bool huber_loss = true;       // Huber (Nature DQN's error clipping) instead of the squared error of Eq. 12
  double max_grad_norm = 10.0;  // gradient norm clip (0: off)
  bool double_dqn = false;      // the online network picks a', the target network values it (van Hasselt 2016)
  int augment_shift_px = 0;     // px, random shift of every replayed state, pad and crop (DrQ, Kostrikov 2021); 0: off
  double augment_brightness = 0;  // unitless, half-range of each replayed state's colour scale U(1 - b, 1 + b); 0: off
  double augment_noise = 0;     // std of the Gaussian noise on each replayed colour pixel, [0, 1] intensity units; 0: off
  // Weight of the auxiliary head's squared error against the batch's frame_floats (the scaled
  // p_C_T - r* of each state's newest frame), added to the TD or imitation loss; needs a
  // network with spec.aux_outputs.
  double aux_weight = 0;
};

struct UpdateStats {
  double loss = 0;                // mean (importance-weighted) TD loss of the minibatch
  double mean_q = 0;              // mean Q(s, a) of the replayed actions
  std::vector<float> td_errors;   // y - Q(s, a) per transition, for prioritized replay
  double aux_loss = 0;            // mean squared error of the auxiliary head, unweighted (0 without one)
};

// One Q-network for acting.
class NetworkBackend {
 public:
  virtual ~NetworkBackend() = default;
  virtual long parameter_count() const = 0;
  // n x 11 Q-values, row-major, in inference mode.
  virtual std::vector<float> q_values(const std::uint8_t* states, int n) const = 0;
  // The weights as bytes (torch's archive format), and back; load throws InputError naming
  // `file` and `section` when the bytes do not fit the network.
  virtual std::string serialize() const = 0;
  virtual void load(const std::string& bytes, const std::string& file, const std::string& section) = 0;
};

// The online and target networks with their Adam optimizer.
class LearnerBackend {
 public:
  virtual ~LearnerBackend() = default;
  virtual std::vector<float> q_values(const std::uint8_t* states, int n) const = 0;
  virtual UpdateStats update(const ReplayBatch& batch) = 0;
  // One Adam step of imitation: the cross-entropy of the online network's 11 outputs, read as
  // logits, against the batch's actions (a teacher's labels). UpdateStats::mean_q holds the
  // share of the batch whose argmax already equals the label.
  virtual UpdateStats imitate(const ReplayBatch& batch) = 0;
  virtual void sync_target() = 0;  // theta- <- theta
  // section: "online", "target" or "optimizer".
  virtual std::string serialize(const std::string& section) const = 0;
  virtual void load(const std::string& section, const std::string& bytes, const std::string& file) = 0;
};

// The recurrent TD3 (agents/rtd3/README.md): Fujimoto et al. 2018's twin critics, delayed
// actor updates and target smoothing, with a recurrent actor that sees only images and
// critics that see the training run's privileged state.
struct Rtd3Config {
  double gamma = 0.99;              // unitless, reward discount
  double actor_learning_rate = 1e-4;   // Adam step size of the actor
  double critic_learning_rate = 3e-4;  // Adam step size of the critics
  double tau = 0.005;               // unitless, Polyak rate of the target critics per update
  double target_noise = 0.2;        // std of the smoothing noise on the bootstrap action (action units)
  double target_noise_clip = 0.5;   // that noise's clip (action units)
  int policy_delay = 2;             // critic updates per actor update
  int critic_state_size = 8;        // floats of the privileged state (app/train/privileged_state.h)
  double max_grad_norm = 10.0;      // gradient norm clip of both networks (0: off)
};

struct Rtd3Stats {
  double critic_loss = 0;       // mean squared TD error of the two critics, summed
  double actor_loss = 0;        // -Q1(s, pi(s)) of the last actor update
  double mean_q = 0;            // mean Q1(s, a) of the replayed actions
  bool actor_updated = false;   // whether this update moved the actor
};

// The recurrent actor alone, for acting.
class ActorBackend {
 public:
  virtual ~ActorBackend() = default;
  virtual long parameter_count() const = 0;
  // n x action_size actions in [-1, 1], row-major, for n states of window frames each, and
  // (spec.previous_action) the n x action_size actions flown last (nullptr: zeros).
  virtual std::vector<float> actions(const std::uint8_t* states, int n, const float* previous) const = 0;
  virtual std::string serialize() const = 0;
  virtual void load(const std::string& bytes, const std::string& file, const std::string& section) = 0;
};

// The actor, the twin critics, their targets and both optimizers.
class Rtd3Backend {
 public:
  virtual ~Rtd3Backend() = default;
  virtual std::vector<float> actions(const std::uint8_t* states, int n, const float* previous) const = 0;
  // One critic step on the batch (1-step transitions with frame_floats = the privileged state,
  // then with spec.previous_action the action that led to the frame, and action_floats = the
  // flown action), an actor step every policy_delay calls, and the
  // Polyak update of the target critics.
  virtual Rtd3Stats update(const ReplayBatch& batch) = 0;
  // section: "actor", "critic", "critic_target", "actor_optimizer" or "critic_optimizer".
  virtual std::string serialize(const std::string& section) const = 0;
  virtual void load(const std::string& section, const std::string& bytes, const std::string& file) = 0;
};

class TorchModule {
 public:
  virtual ~TorchModule() = default;
  // A fresh network, initialised from `seed`; without one it leaves torch's generator alone
  // (for a network whose weights are loaded next).
  virtual std::unique_ptr<NetworkBackend> make_network(const NetworkSpec& spec, std::optional<std::uint64_t> seed) = 0;
  virtual std::unique_ptr<LearnerBackend> make_learner(const NetworkSpec& spec, const LearnerConfig& config,
                                                       std::uint64_t seed) = 0;
  virtual std::unique_ptr<ActorBackend> make_actor(const ActorSpec& spec, std::optional<std::uint64_t> seed) = 0;
  virtual std::unique_ptr<Rtd3Backend> make_rtd3_learner(const ActorSpec& spec, const Rtd3Config& config,
                                                         std::uint64_t seed) = 0;
  // Intra-op threads: threads <= 0 means $AVT_TORCH_THREADS, else 1 (agents/dqn/torch_runtime.h).
  virtual void configure_threads(int threads) = 0;
  virtual int threads() const = 0;
};

// Opens the module on the first call: $AVT_TORCH_MODULE, else libavt_torch.so in the
// executable's folder or its ../lib, else where the build put it.
TorchModule& torch_module();

}  // namespace avt
