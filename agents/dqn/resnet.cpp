#include "agents/dqn/resnet.h"

namespace avt {

namespace {

using torch::nn::BatchNorm2d;
using torch::nn::Conv2d;
using torch::nn::Conv2dOptions;

Conv2d conv(int in, int out, int kernel, int stride) {
  return Conv2d(Conv2dOptions(in, out, kernel).stride(stride).padding(kernel / 2).bias(false));
}

// Residual unit 1 of paper Fig. 11 (ResNet-18/34) or unit 2 (ResNet-50), with a projection
// shortcut whenever the shape changes.
struct ResidualUnitImpl : torch::nn::Module {
  ResidualUnitImpl(int in, int planes, int stride, bool bottleneck) {
    const int out = bottleneck ? planes * 4 : planes;
    if (bottleneck) {
      body = torch::nn::Sequential(conv(in, planes, 1, 1), BatchNorm2d(planes), torch::nn::ReLU(),
                                   conv(planes, planes, 3, stride), BatchNorm2d(planes), torch::nn::ReLU(),
                                   conv(planes, out, 1, 1), BatchNorm2d(out));
    } else {
      body = torch::nn::Sequential(conv(in, planes, 3, stride), BatchNorm2d(planes), torch::nn::ReLU(),
                                   conv(planes, out, 3, 1), BatchNorm2d(out));
    }
    register_module("body", body);
    if (stride != 1 || in != out) shortcut = register_module("shortcut", torch::nn::Sequential(conv(in, out, 1, stride), BatchNorm2d(out)));
  }
  torch::Tensor forward(torch::Tensor x) {
    torch::Tensor identity = shortcut ? shortcut->forward(x) : x;
    return torch::relu(body->forward(x) + identity);
  }
  torch::nn::Sequential body{nullptr};
  torch::nn::Sequential shortcut{nullptr};
};
TORCH_MODULE(ResidualUnit);

constexpr int kStemWidth = 64;
constexpr int kStageWidths[4] = {64, 128, 256, 512};

}  // namespace

ResNetImpl::ResNetImpl(const NetworkSpec& spec, const std::vector<int>& blocks, bool bottleneck) {
  stem = register_module("stem", torch::nn::Sequential(
                                     conv(spec.input_channels(), kStemWidth, 7, 2), BatchNorm2d(kStemWidth),
                                     torch::nn::ReLU(),
                                     torch::nn::MaxPool2d(torch::nn::MaxPool2dOptions(3).stride(2).padding(1))));
  // Stage s has blocks[s] units; all but the first stage halve the side in their first unit.
  stages = torch::nn::Sequential();
  int in = kStemWidth;
  for (int s = 0; s < 4; ++s)
    for (int b = 0; b < blocks[s]; ++b) {
      const int stride = (s > 0 && b == 0) ? 2 : 1;
      stages->push_back(ResidualUnit(in, kStageWidths[s], stride, bottleneck));
      in = bottleneck ? kStageWidths[s] * 4 : kStageWidths[s];
    }
  register_module("stages", stages);
  head = register_module("head", torch::nn::Linear(in, spec.actions));
  use_channels_last();
}

void ResNetImpl::use_channels_last() {
  torch::NoGradGuard no_grad;
  for (torch::Tensor& p : parameters())
    if (p.dim() == 4) p.set_data(p.contiguous(at::MemoryFormat::ChannelsLast));
}

torch::Tensor ResNetImpl::forward(torch::Tensor x) {
  // One parameter tells: loading replaces all of them in the file's layout.
  if (!stem[0]->as<torch::nn::Conv2d>()->weight.is_contiguous(at::MemoryFormat::ChannelsLast)) use_channels_last();
  x = stages->forward(stem->forward(x.contiguous(at::MemoryFormat::ChannelsLast)));
  return head(torch::adaptive_avg_pool2d(x, {1, 1}).flatten(1));
}

}  // namespace avt
