#include "engine/sensors/camera_model.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "engine/image/cv_image.h"
#include "engine/sensors/noise_field.h"
#include "engine/sensors/row_stripes.h"

namespace avt {

namespace {

// Adds the shot and read noise in place: sigma^2 = s / electrons_per_level + read^2. No
// reduction in the loop, so GCC vectorises it.
void add_sensor_noise(const CameraSensorSpec& spec, const SensorState& state, Image32f3& signal,
                      const Image32f3& noise) {
  const float shot_scale = spec.shot_noise ? static_cast<float>(1.0 / state.electrons_per_level) : 0.0f;
  const float read_var = static_cast<float>(state.read_noise_levels * state.read_noise_levels);
  const int count = signal.width_px() * 3;
  for_row_stripes(signal.height_px(), [&](int y_begin, int y_end) {
    for (int y = y_begin; y < y_end; ++y) {
      float* s = signal.row(y);
      const float* n = noise.row(y);
      for (int i = 0; i < count; ++i) {
        const float level = std::max(s[i], 0.0f);
        s[i] = std::max(level + std::sqrt(level * shot_scale + read_var) * n[i], 0.0f);
      }
    }
  });
}

// One pass of the spill along every column, rows in `order` (+1 down, -1 up): each pixel
// takes what it can hold of the charge carried from the pixels before it. Columns are
// independent, so stripes of them run in parallel.
void spill_pass(Image32f3& signal, const Image32f3& excess, float saturation, int order, std::vector<float>& carry) {
  const int count = signal.width_px() * 3;
  carry.assign(static_cast<std::size_t>(count), 0.0f);
  for_row_stripes(count, [&](int i_begin, int i_end) {
    for (int k = 0; k < signal.height_px(); ++k) {
      const int y = order > 0 ? k : signal.height_px() - 1 - k;
      float* s = signal.row(y);
      const float* e = excess.row(y);
      for (int i = i_begin; i < i_end; ++i) {
        carry[i] += e[i];
        const float take = std::min(carry[i], saturation - s[i]);
        s[i] += take;
        carry[i] -= take;
      }
    }
  });
}

// Clips at saturation and spreads bloom_fraction of the excess, half up and half down; the
// spill passes run only on frames where something clipped.
void saturate_and_bloom(const CameraSensorSpec& spec, CameraModelScratch& scratch) {
  Image32f3& signal = scratch.signal_levels;
  Image32f3& excess = scratch.excess_levels;
  const float saturation = static_cast<float>(spec.saturation_level);
  const float half_share = static_cast<float>(spec.bloom_fraction / 2);
  excess.create(signal.width_px(), signal.height_px());
  const int count = signal.width_px() * 3;
  std::atomic<bool> clipped = false;
  for_row_stripes(signal.height_px(), [&](int y_begin, int y_end) {
    int stripe_clipped = 0;
    for (int y = y_begin; y < y_end; ++y) {
      float* s = signal.row(y);
      float* e = excess.row(y);
      for (int i = 0; i < count; ++i) {
        stripe_clipped |= s[i] > saturation;
        e[i] = std::max(s[i] - saturation, 0.0f) * half_share;
        s[i] = std::min(s[i], saturation);
      }
    }
    if (stripe_clipped) clipped = true;
  });
  if (!clipped || half_share <= 0) return;
  spill_pass(signal, excess, saturation, +1, scratch.carry);
  spill_pass(signal, excess, saturation, -1, scratch.carry);
}

}  // namespace

double next_auto_gain(const CameraSensorSpec& spec, double gain, double mean_level, double dt_s) {
  if (mean_level <= 0 || dt_s <= 0) return gain;
  const double wanted = std::clamp(spec.target_level / mean_level, spec.min_gain, spec.max_gain);
  const double alpha = 1.0 - std::exp(-dt_s / spec.time_constant_s);
  return gain + alpha * (wanted - gain);
}

void apply_camera_model(const CameraSensorSpec& spec, SensorState& state, double dt_s, const Image8u3& rendered,
                        Image8u3& out, CameraModelScratch& scratch) {
  const cv::Mat in = cv_view(rendered);
  if (spec.exposure == ExposureMode::Auto) {
    const cv::Scalar mean = cv::mean(in);
    state.gain = next_auto_gain(spec, state.gain, (mean[0] + mean[1] + mean[2]) / 3.0, dt_s);
  }
  const int w = rendered.width_px(), h = rendered.height_px();
  scratch.signal_levels.create(w, h);
  cv::Mat signal = cv_view(scratch.signal_levels);
  // OpenCV's convertTo runs on one thread: stripes of rows here.
  for_row_stripes(h, [&](int y_begin, int y_end) {
    in.rowRange(y_begin, y_end).convertTo(signal.rowRange(y_begin, y_end), CV_32FC3, state.gain);
  });
  scratch.noise.create(w, h);
  fill_standard_normal(state.rng, scratch.noise);
  add_sensor_noise(spec, state, scratch.signal_levels, scratch.noise);
  saturate_and_bloom(spec, scratch);
  out.create(w, h);
  cv::Mat read_out = cv_view(out);
  for_row_stripes(h, [&](int y_begin, int y_end) {  // rounds and saturates to [0, 255]
    signal.rowRange(y_begin, y_end).convertTo(read_out.rowRange(y_begin, y_end), CV_8UC3);
  });
}

}  // namespace avt
