#pragma once
// ResNet-18/34 (basic blocks) and ResNet-50 (bottleneck blocks) of He et al. as Q-networks
// (paper §IV-C): the stem takes the stacked colour/depth channels instead of RGB, and the
// classifier is an 11-way action-value head. Torch header: include only from agents/dqn/*.cpp.
#include <vector>

#include "agents/dqn/q_network.h"

namespace avt {

struct ResNetImpl : QNetworkImpl {
  // blocks per stage (e.g. {2, 2, 2, 2}); bottleneck selects the 1x1-3x3-1x1 unit (expansion 4).
  ResNetImpl(const NetworkSpec& spec, const std::vector<int>& blocks, bool bottleneck);
  torch::Tensor forward(torch::Tensor states) override;

  torch::nn::Sequential stem{nullptr};    // 7x7 stride 2, BN, ReLU, 3x3 max-pool stride 2
  torch::nn::Sequential stages{nullptr};  // four stages of residual units, widths 64..512
  torch::nn::Linear head{nullptr};        // global average pool -> 11 action values
};

}  // namespace avt
