#include "agents/dqn/convnet.h"

namespace avt {

namespace {
// Widths chosen for CPU cost (agents/dqn/README.md, "Network size").
constexpr int kMergeChannels = 8;
constexpr int kConv1Channels = 16;
constexpr int kConv2Channels = 32;
constexpr int kConv3Channels = 32;
constexpr int kFc1Units = 256;
constexpr int kFc2Units = 128;
// Each conv-pool stage halves the side twice (stride-2 conv) or once (stride-1 conv).
constexpr int kTotalDownsampling = 16;
}  // namespace

ConvNetImpl::ConvNetImpl(const NetworkSpec& spec) {
  using torch::nn::Conv2dOptions;
  merge = register_module("merge", torch::nn::Conv2d(Conv2dOptions(spec.input_channels(), kMergeChannels, 1)));
  conv1 = register_module("conv1", torch::nn::Conv2d(Conv2dOptions(kMergeChannels, kConv1Channels, 4).stride(2).padding(1)));
  conv2 = register_module("conv2", torch::nn::Conv2d(Conv2dOptions(kConv1Channels, kConv2Channels, 3).padding(1)));
  conv3 = register_module("conv3", torch::nn::Conv2d(Conv2dOptions(kConv2Channels, kConv3Channels, 3).padding(1)));
  const int side = spec.resolution_px / kTotalDownsampling;
  fc1 = register_module("fc1", torch::nn::Linear(kConv3Channels * side * side, kFc1Units));
  fc2 = register_module("fc2", torch::nn::Linear(kFc1Units, kFc2Units));
  head = register_module("head", torch::nn::Linear(kFc2Units, spec.actions));
  if (spec.dueling) value = register_module("value", torch::nn::Linear(kFc2Units, 1));
  if (spec.aux_outputs > 0) aux = register_module("aux", torch::nn::Linear(kFc2Units, spec.aux_outputs));
  dropout = register_module("dropout", torch::nn::Dropout(spec.dropout));
}

torch::Tensor ConvNetImpl::forward(torch::Tensor x) { return q_from(features(std::move(x))); }

std::pair<torch::Tensor, torch::Tensor> ConvNetImpl::forward_with_aux(torch::Tensor x) {
  if (!aux) return QNetworkImpl::forward_with_aux(x);
  const torch::Tensor f = features(std::move(x));
  return {q_from(f), aux(f)};
}

torch::Tensor ConvNetImpl::features(torch::Tensor x) {
  // Merge channels per pixel, then conv -> ReLU -> max-pool three times.
  x = torch::relu(merge(x));
  x = torch::max_pool2d(torch::relu(conv1(x)), 2);
  x = torch::max_pool2d(torch::relu(conv2(x)), 2);
  x = torch::max_pool2d(torch::relu(conv3(x)), 2);
  // Two hidden FC layers, dropout after the first.
  x = dropout(torch::relu(fc1(x.flatten(1))));
  return torch::relu(fc2(x));
}

torch::Tensor ConvNetImpl::q_from(const torch::Tensor& x) {
  if (!value) return head(x);
  // Dueling: Q = V + A - mean_a A, so V is identifiable and learns from every action.
  const torch::Tensor advantage = head(x);
  return value(x) + advantage - advantage.mean(1, true);
}

}  // namespace avt
