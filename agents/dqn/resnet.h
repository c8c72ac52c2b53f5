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
  // Runs in channels-last (NHWC) layout, input and convolution weights alike: on CPU the
  // batch-1 forward of ResNet-18 at 64 px takes about 20 % less time than in NCHW (agents/dqn/
  // README.md, "ResNet on CPU"). Weights loaded from a file arrive in the layout they were
  // saved in, so the first forward after a load converts them once.
  torch::Tensor forward(torch::Tensor states) override;

  torch::nn::Sequential stem{nullptr};    // 7x7 stride 2, BN, ReLU, 3x3 max-pool stride 2
  torch::nn::Sequential stages{nullptr};  // four stages of residual units, widths 64..512
  torch::nn::Linear head{nullptr};        // global average pool -> 11 action values

 private:
  void use_channels_last();  // every 4-D parameter in NHWC layout, values unchanged
};

}  // namespace avt
