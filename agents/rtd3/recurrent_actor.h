#pragma once
// The recurrent actor (torch side): each RGB-D frame through a small convolutional encoder,
// the window's features through a GRU, and a tanh head on its last output. The GRU starts
// from zero at the window's oldest frame, in training and in acting alike, so the two see
// exactly the same computation. Torch header: include only from agents/rtd3/*.cpp and tests.
#include <torch/torch.h>

#include "agents/rtd3/actor_spec.h"

namespace avt {

struct RecurrentActorImpl : torch::nn::Module {
  explicit RecurrentActorImpl(const ActorSpec& spec);
  // B x (K * 4) x H x W floats in [0, 1], K >= 1 frames oldest first -> B x K x features.
  torch::Tensor encode(const torch::Tensor& frames);
  // B x K x features (and B x action_size actions flown last, when the spec reads them; else
  // an undefined tensor) -> B x action_size in [-1, 1], after the K-th frame.
  torch::Tensor act(const torch::Tensor& features, const torch::Tensor& previous);
  torch::Tensor forward(const torch::Tensor& frames, const torch::Tensor& previous) {
    return act(encode(frames), previous);
  }

  torch::nn::Conv2d conv1{nullptr};  // 4x4 stride 2, then max-pool 2
  torch::nn::Conv2d conv2{nullptr};  // 3x3, then max-pool 2
  torch::nn::Conv2d conv3{nullptr};  // 3x3 (side / 16 after it)
  torch::nn::Linear features{nullptr};
  torch::nn::GRU gru{nullptr};
  torch::nn::Linear hidden{nullptr};
  torch::nn::Linear head{nullptr};
  bool reads_previous_action = false;
};
using RecurrentActorPtr = std::shared_ptr<RecurrentActorImpl>;

// The twin critics Q1, Q2 over (privileged state, action): two MLPs.
struct TwinCriticImpl : torch::nn::Module {
  TwinCriticImpl(int state_size, int action_size);
  // B x state_size, B x action_size -> (Q1, Q2), each B.
  std::pair<torch::Tensor, torch::Tensor> forward(const torch::Tensor& state, const torch::Tensor& action);
  torch::Tensor q1(const torch::Tensor& state, const torch::Tensor& action);

  torch::nn::Sequential net1{nullptr};
  torch::nn::Sequential net2{nullptr};
};
using TwinCriticPtr = std::shared_ptr<TwinCriticImpl>;

}  // namespace avt
