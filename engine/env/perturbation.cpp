#include "engine/env/perturbation.h"

#include <opencv2/core.hpp>

#include "engine/image/cv_image.h"

namespace avt {

PerturbationModel PerturbationModel::from(const PerturbationSpec& s) {
  return {s.actuator_noise, s.noise_std, s.time_delay, s.max_delay_s, s.blur_level + 1};
}

PerturbationDraw draw_perturbation(const PerturbationModel& spec, std::mt19937_64& rng) {
  PerturbationDraw draw;
  if (spec.actuator_noise) draw.noise_factor = std::normal_distribution<double>(1.0, spec.noise_std)(rng);
  if (spec.time_delay) draw.delay_s = std::uniform_real_distribution<double>(0.0, spec.max_delay_s)(rng);
  return draw;
}

template <class ImageT>
FrameBlur<ImageT>::FrameBlur(const FrameBlur& other)
    : frame_count_(other.frame_count_), next_(other.next_), sum_(other.sum_.clone()) {
  for (const ImageT& frame : other.history_) history_.push_back(frame.clone());
}

template <class ImageT>
FrameBlur<ImageT>& FrameBlur<ImageT>::operator=(const FrameBlur& other) {
  if (this != &other) *this = FrameBlur(other);
  return *this;
}

template <class ImageT>
void FrameBlur<ImageT>::reset(const ImageT& first) {
  history_.clear();
  for (int i = 0; i < frame_count_; ++i) history_.push_back(first.clone());
  sum_.create(first.width_px(), first.height_px());
  cv::Mat sum = cv_view(sum_);
  cv_view(first).convertTo(sum, sum.type(), frame_count_);
  next_ = 0;
}

template <class ImageT>
void FrameBlur<ImageT>::push(const ImageT& frame, ImageT& out) {
  if (frame_count_ == 1) {
    out = frame.clone();
    return;
  }
  // Running sum: subtract the frame that leaves the window, add the new one. Every output has
  // its final size and type, so OpenCV writes in place.
  cv::Mat sum = cv_view(sum_), oldest = cv_view(history_[next_]);
  const cv::Mat incoming = cv_view(frame);
  cv::subtract(sum, oldest, sum, cv::noArray(), sum.type());
  cv::add(sum, incoming, sum, cv::noArray(), sum.type());
  incoming.copyTo(oldest);
  next_ = (next_ + 1) % history_.size();
  mean(out);
}

template <class ImageT>
void FrameBlur<ImageT>::mean(ImageT& out) const {
  if (frame_count_ == 1) {
    out = history_.empty() ? ImageT() : history_.front().clone();
    return;
  }
  out.create(sum_.width_px(), sum_.height_px());
  cv::Mat mean = cv_view(out);
  cv_view(sum_).convertTo(mean, mean.type(), 1.0 / frame_count_);
}

// The camera's two images are the only ones blurred.
template class FrameBlur<Image8u3>;
template class FrameBlur<Image32f1>;

}  // namespace avt
