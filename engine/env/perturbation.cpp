#include "engine/env/perturbation.h"

namespace avt {

PerturbationDraw draw_perturbation(const PerturbationSpec& spec, std::mt19937_64& rng) {
  PerturbationDraw draw;
  if (spec.actuator_noise) draw.noise_factor = std::normal_distribution<double>(1.0, spec.noise_std)(rng);
  if (spec.time_delay) draw.delay_s = std::uniform_real_distribution<double>(0.0, spec.max_delay_s)(rng);
  return draw;
}

FrameBlur::FrameBlur(const FrameBlur& other)
    : frame_count_(other.frame_count_), next_(other.next_), sum_(other.sum_.clone()) {
  for (const cv::Mat& frame : other.history_) history_.push_back(frame.clone());
}

FrameBlur& FrameBlur::operator=(const FrameBlur& other) {
  if (this != &other) *this = FrameBlur(other);
  return *this;
}

void FrameBlur::reset(const cv::Mat& first) {
  history_.resize(frame_count_);
  for (cv::Mat& frame : history_) first.copyTo(frame);
  first.convertTo(sum_, CV_MAKETYPE(CV_32F, first.channels()), frame_count_);
  next_ = 0;
}

void FrameBlur::push(const cv::Mat& frame, cv::Mat& out) {
  if (frame_count_ == 1) {
    frame.copyTo(out);
    return;
  }
  // Running sum: subtract the frame that leaves the window, add the new one.
  cv::subtract(sum_, history_[next_], sum_, cv::noArray(), sum_.type());
  cv::add(sum_, frame, sum_, cv::noArray(), sum_.type());
  frame.copyTo(history_[next_]);
  next_ = (next_ + 1) % history_.size();
  mean(frame.type(), out);
}

void FrameBlur::mean(int type, cv::Mat& out) const {
  if (frame_count_ == 1) {
    history_.empty() ? void(out.release()) : history_.front().copyTo(out);
    return;
  }
  sum_.convertTo(out, type, 1.0 / frame_count_);
}

}  // namespace avt
