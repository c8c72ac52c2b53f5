#pragma once
// The torch side of the Q-networks. This header pulls in LibTorch: include it only from
// agents/dqn/*.cpp and tests, never from a header the rest of the project sees.
#include <torch/torch.h>

#include <cstdint>
#include <memory>
#include <string>
#include <utility>

#include "agents/dqn/network_spec.h"

namespace avt {

// A Q-network: a batch of states (B x C x H x W, floats in [0, 1]) -> Q-values (B x 11).
struct QNetworkImpl : torch::nn::Module {
  virtual torch::Tensor forward(torch::Tensor states) = 0;
  // The Q-values and the auxiliary head's outputs (B x spec.aux_outputs) of one pass; only a
  // network built with an auxiliary head has it (the ConvNet), others throw std::logic_error.
  virtual std::pair<torch::Tensor, torch::Tensor> forward_with_aux(torch::Tensor states);
};
using QNetworkPtr = std::shared_ptr<QNetworkImpl>;

// Builds the network `spec` describes, freshly initialised.
QNetworkPtr make_q_network(const NetworkSpec& spec);

// uint8 states as stored (n x spec.state_bytes(), planar frames oldest first) -> n x C x H x W floats / 255.
torch::Tensor states_to_tensor(const std::uint8_t* states, int n, const NetworkSpec& spec);

// The network's weights as bytes (torch's archive format), and back. Loading checks every
// parameter and buffer against the network `spec` describes, so a checkpoint of another
// shape is an InputError naming `file` and the first mismatching tensor, never a crash.
// Any module: the Q-networks and the recurrent TD3's actor and critics (agents/rtd3).
using ModulePtr = std::shared_ptr<torch::nn::Module>;
std::string serialize_network(const ModulePtr& network);
void load_network(const ModulePtr& network, const std::string& bytes, const std::string& file,
                  const std::string& section);

// Copies every parameter and buffer (the target-network update).
void copy_network(const ModulePtr& from, const ModulePtr& to);

// An optimizer's state (Adam's moments) as bytes, and back; a bad archive is an InputError
// naming `file` and `section`.
std::string serialize_optimizer(const torch::optim::Optimizer& optimizer);
void load_optimizer(torch::optim::Optimizer& optimizer, const std::string& bytes, const std::string& file,
                    const std::string& section);

}  // namespace avt
