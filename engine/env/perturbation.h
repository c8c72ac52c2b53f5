#pragma once
// The three perturbations of paper §II-B: actuator noise, time delay and image blur.
#include <random>
#include <vector>

#include "engine/image/image.h"
#include "engine/scene/scene_spec.h"

namespace avt {

// One step's draws; neutral values when a perturbation is off.
struct PerturbationDraw {
  double noise_factor = 1.0;  // unitless, f_a ~ N(1, noise_std)
  double delay_s = 0.0;       // s, D ~ U(0, max_delay_s)
};

// The actuator perturbations as compiled numbers (CompiledWorld holds one).
struct PerturbationModel {
  bool actuator_noise = false;  // command *= f_a once per step
  double noise_std = 0.3;       // unitless, std of f_a ~ N(1, noise_std)
  bool time_delay = false;      // period becomes dt + D
  double max_delay_s = 0.5;     // s, D ~ U(0, max_delay_s)
  int blur_frames = 1;          // frames averaged into each observation (blur level + 1)

  static PerturbationModel from(const PerturbationSpec& spec);
};

// Draws from the episode's own generator, never a global one (determinism).
PerturbationDraw draw_perturbation(const PerturbationModel& model, std::mt19937_64& rng);
inline PerturbationDraw draw_perturbation(const PerturbationSpec& spec, std::mt19937_64& rng) {
  return draw_perturbation(PerturbationModel::from(spec), rng);
}

// Mean of the last N = level + 1 frames (level 0 passes frames through unchanged), for the
// camera's colour (Image8u3) and depth (Image32f1); defined for those two in perturbation.cpp.
// Copies are deep, so a copied episode state owns its own history.
template <class ImageT>
class FrameBlur {
 public:
  explicit FrameBlur(int level = 0) : frame_count_(level + 1) {}
  FrameBlur(const FrameBlur& other);
  FrameBlur& operator=(const FrameBlur& other);
  FrameBlur(FrameBlur&&) = default;
  FrameBlur& operator=(FrameBlur&&) = default;
  // Starts a new episode: the history is filled with `first`.
  void reset(const ImageT& first);
  // Pushes a frame and writes the average of the history to `out`.
  void push(const ImageT& frame, ImageT& out);
  // Writes the average of the history as it stands (what the last push wrote).
  void mean(ImageT& out) const;

 private:
  using Sum = Image<float, ImageT::kChannels>;
  int frame_count_;
  std::vector<ImageT> history_;  // ring buffer of the last frames, each its own copy
  std::size_t next_ = 0;         // ring index to overwrite next
  Sum sum_;                      // running sum in float, so the mean costs O(pixels)
};

}  // namespace avt
