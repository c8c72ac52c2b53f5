#pragma once
// The LibTorch side of the recurrent TD3, built into libavt_torch.so: what TorchModule's
// make_actor and make_rtd3_learner return (agents/dqn/torch_module.h).
#include <memory>
#include <optional>

#include "agents/dqn/torch_module.h"

namespace avt {

std::unique_ptr<ActorBackend> make_actor_torch(const ActorSpec& spec, std::optional<std::uint64_t> seed);
std::unique_ptr<Rtd3Backend> make_rtd3_torch(const ActorSpec& spec, const Rtd3Config& config, std::uint64_t seed);

}  // namespace avt
