#include "agents/rtd3/recurrent_actor.h"

namespace avt {

namespace {
// Sized like the DQN's ConvNet trunk (agents/dqn/convnet.cpp), for CPU cost.
constexpr int kActorFrameChannels = 4;  // R, G, B, depth
constexpr int kActorConv1Channels = 16;
constexpr int kActorConv2Channels = 32;
constexpr int kActorConv3Channels = 32;
constexpr int kActorDownsampling = 16;
constexpr int kFeatures = 128;      // per frame, into the GRU
constexpr int kGruUnits = 128;
constexpr int kHiddenUnits = 64;
constexpr int kCriticUnits = 256;
// The head's last layer starts near zero, so a fresh actor holds still instead of saturating.
constexpr double kHeadInitRange = 3e-3;

torch::nn::Sequential critic_mlp(int inputs) {
  return torch::nn::Sequential(torch::nn::Linear(inputs, kCriticUnits), torch::nn::ReLU(),
                               torch::nn::Linear(kCriticUnits, kCriticUnits), torch::nn::ReLU(),
                               torch::nn::Linear(kCriticUnits, 1));
}
}  // namespace

RecurrentActorImpl::RecurrentActorImpl(const ActorSpec& spec) {
  using torch::nn::Conv2dOptions;
  conv1 = register_module("conv1", torch::nn::Conv2d(Conv2dOptions(kActorFrameChannels, kActorConv1Channels, 4).stride(2).padding(1)));
  conv2 = register_module("conv2", torch::nn::Conv2d(Conv2dOptions(kActorConv1Channels, kActorConv2Channels, 3).padding(1)));
  conv3 = register_module("conv3", torch::nn::Conv2d(Conv2dOptions(kActorConv2Channels, kActorConv3Channels, 3).padding(1)));
  const int side = spec.resolution_px / kActorDownsampling;
  features = register_module("features", torch::nn::Linear(kActorConv3Channels * side * side, kFeatures));
  gru = register_module("gru", torch::nn::GRU(torch::nn::GRUOptions(kFeatures, kGruUnits).batch_first(true)));
  reads_previous_action = spec.previous_action;
  const int head_inputs = kGruUnits + (spec.previous_action ? spec.action_size : 0);
  hidden = register_module("hidden", torch::nn::Linear(head_inputs, kHiddenUnits));
  head = register_module("head", torch::nn::Linear(kHiddenUnits, spec.action_size));
  torch::NoGradGuard no_grad;
  head->weight.uniform_(-kHeadInitRange, kHeadInitRange);
  head->bias.uniform_(-kHeadInitRange, kHeadInitRange);
}

torch::Tensor RecurrentActorImpl::encode(const torch::Tensor& frames) {
  // Every frame alone through the same encoder: (B K) x 4 x H x W.
  const std::int64_t batch = frames.size(0), count = frames.size(1) / kActorFrameChannels;
  torch::Tensor x = frames.reshape({batch * count, kActorFrameChannels, frames.size(2), frames.size(3)});
  x = torch::max_pool2d(torch::relu(conv1(x)), 2);
  x = torch::max_pool2d(torch::relu(conv2(x)), 2);
  x = torch::max_pool2d(torch::relu(conv3(x)), 2);
  x = torch::relu(features(x.flatten(1)));
  return x.reshape({batch, count, kFeatures});
}

torch::Tensor RecurrentActorImpl::act(const torch::Tensor& window_features, const torch::Tensor& previous) {
  // The GRU from a zero state over the window; the head reads its output after the last frame
  // (and the action flown last).
  const torch::Tensor outputs = std::get<0>(gru(window_features));
  torch::Tensor last = outputs.select(1, outputs.size(1) - 1);
  if (reads_previous_action) last = torch::cat({last, previous}, 1);
  return torch::tanh(head(torch::relu(hidden(last))));
}

TwinCriticImpl::TwinCriticImpl(int state_size, int action_size) {
  net1 = register_module("q1", critic_mlp(state_size + action_size));
  net2 = register_module("q2", critic_mlp(state_size + action_size));
}

std::pair<torch::Tensor, torch::Tensor> TwinCriticImpl::forward(const torch::Tensor& state, const torch::Tensor& action) {
  const torch::Tensor input = torch::cat({state, action}, 1);
  return {net1->forward(input).squeeze(1), net2->forward(input).squeeze(1)};
}

torch::Tensor TwinCriticImpl::q1(const torch::Tensor& state, const torch::Tensor& action) {
  return net1->forward(torch::cat({state, action}, 1)).squeeze(1);
}

}  // namespace avt
