#pragma once
// The paper's ConvNet (§IV-C), sized for CPU: a 1x1 convolution that merges the colour,
// depth and history channels, three convolutions each followed by max-pooling, an extra
// fully connected layer and dropout. Torch header: include only from agents/dqn/*.cpp.
#include "agents/dqn/q_network.h"

namespace avt {

struct ConvNetImpl : QNetworkImpl {
  explicit ConvNetImpl(const NetworkSpec& spec);
  torch::Tensor forward(torch::Tensor states) override;
  std::pair<torch::Tensor, torch::Tensor> forward_with_aux(torch::Tensor states) override;
  // The 128 features of the second FC layer, which the action values and the auxiliary head share.
  torch::Tensor features(torch::Tensor states);
  // Action values from those features.
  torch::Tensor q_from(const torch::Tensor& features);

  torch::nn::Conv2d merge{nullptr};  // 1x1: C_in -> kMergeChannels
  torch::nn::Conv2d conv1{nullptr};  // 4x4 stride 2, then max-pool 2
  torch::nn::Conv2d conv2{nullptr};  // 3x3, then max-pool 2
  torch::nn::Conv2d conv3{nullptr};  // 3x3, then max-pool 2
  torch::nn::Linear fc1{nullptr};    // features -> 256, then dropout
  torch::nn::Linear fc2{nullptr};    // the extra FC layer: 256 -> 128
  torch::nn::Linear head{nullptr};   // 128 -> 11 action values (the advantages A with a dueling head)
  torch::nn::Linear value{nullptr};  // 128 -> 1, the state value V (dueling head only)
  torch::nn::Linear aux{nullptr};    // 128 -> spec.aux_outputs, the auxiliary head (training signal only)
  torch::nn::Dropout dropout{nullptr};
};

}  // namespace avt
