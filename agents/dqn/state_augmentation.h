#pragma once
// Augmentations of replayed states during training, so the network cannot key on what a real
// orbit changes: exact pixel positions (a random shift), the exposure and the sensor noise (a
// photometric jitter). States are n x (history x channels) x H x W floats in [0, 1], frames
// oldest first, each frame's colour channels before its depth (agents/dqn/q_network.h).
// This header pulls in LibTorch: include it only from libavt_torch.so's files and tests.
#include <torch/torch.h>

#include "agents/dqn/network_spec.h"

namespace avt {

struct StateAugmentation {
  int shift_px = 0;         // px, pad-and-crop range of the random shift (0: off)
  double brightness = 0;    // unitless, half-range b of the exposure factor U(1 - b, 1 + b) (0: off)
  double colour_noise = 0;  // std of the Gaussian noise added to each colour pixel, in [0, 1] intensity units (0: off)
};

// DrQ's random shift (Kostrikov et al. 2021): each state is padded by `pad` px (edge pixels
// repeated) and cropped back at a random offset.
torch::Tensor random_shift(const torch::Tensor& states, int pad);

// Every colour channel of a state is scaled by one factor drawn from U(1 - b, 1 + b) (one
// exposure for the whole frame stack, as an auto-exposure holds it over four frames), then gets
// Gaussian noise of std `noise_std` per pixel, clamped to [0, 1]. Depth channels are left as
// they are: the depth model of the sky already randomises them.
torch::Tensor photometric_jitter(const torch::Tensor& states, const NetworkSpec& spec, double brightness,
                                 double noise_std);

// The configured augmentations in order (shift, then jitter), or the states as they are.
// Draws come from torch's generator, which the learner seeds.
torch::Tensor augment_states(const torch::Tensor& states, const NetworkSpec& spec, const StateAugmentation& augmentation);

}  // namespace avt
