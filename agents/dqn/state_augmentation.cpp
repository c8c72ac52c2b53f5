#include "agents/dqn/state_augmentation.h"

#include <vector>

namespace avt {

torch::Tensor random_shift(const torch::Tensor& states, int pad) {
  const std::int64_t n = states.size(0), side = states.size(2);
  const torch::Tensor padded = torch::replication_pad2d(states, {pad, pad, pad, pad});
  const torch::Tensor offsets = torch::randint(0, 2 * pad + 1, {n, 2}, torch::kInt64);
  std::vector<torch::Tensor> crops;
  crops.reserve(static_cast<std::size_t>(n));
  for (std::int64_t i = 0; i < n; ++i) {
    const std::int64_t dy = offsets[i][0].item<std::int64_t>(), dx = offsets[i][1].item<std::int64_t>();
    crops.push_back(padded[i].narrow(1, dy, side).narrow(2, dx, side));
  }
  return torch::stack(crops);
}

torch::Tensor photometric_jitter(const torch::Tensor& states, const NetworkSpec& spec, double brightness,
                                 double noise_std) {
  const std::int64_t n = states.size(0), channels = states.size(1);
  // 1 on every frame's colour channels, 0 on its depth channel.
  std::vector<float> colour(static_cast<std::size_t>(channels));
  for (std::int64_t c = 0; c < channels; ++c) colour[static_cast<std::size_t>(c)] = c % spec.channels_per_frame() < 3 ? 1.0f : 0.0f;
  const torch::Tensor is_colour = torch::tensor(colour).view({1, channels, 1, 1});
  // The factor is 1 on depth, so depth passes through exactly.
  const torch::Tensor exposure = 1.0 + (torch::rand({n, 1, 1, 1}) * 2.0 - 1.0) * brightness;
  torch::Tensor out = states * (1.0 + (exposure - 1.0) * is_colour);
  if (noise_std > 0) out = out + torch::randn_like(states) * noise_std * is_colour;
  return out.clamp(0.0, 1.0);
}

torch::Tensor augment_states(const torch::Tensor& states, const NetworkSpec& spec, const StateAugmentation& augmentation) {
  torch::Tensor out = augmentation.shift_px > 0 ? random_shift(states, augmentation.shift_px) : states;
  if (augmentation.brightness > 0 || augmentation.colour_noise > 0)
    out = photometric_jitter(out, spec, augmentation.brightness, augmentation.colour_noise);
  return out;
}

}  // namespace avt
