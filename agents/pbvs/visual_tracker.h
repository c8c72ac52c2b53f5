#pragma once
// The 2-D monocular tracker of the PBVS baseline: OpenCV's KCF, CSRT, MIL and legacy MOSSE
// behind one interface. It sees colour only (paper §III-A) and is never re-initialised.
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

namespace avt {

enum class TrackerKind { Kcf, Csrt, Mosse, Mil };

// "kcf", "csrt", "mosse", "mil" (the spec suffix of pbvs:NAME); nullopt for anything else.
std::optional<TrackerKind> tracker_kind_from_name(const std::string& name);
const char* to_string(TrackerKind kind);

class VisualTracker {
 public:
  explicit VisualTracker(TrackerKind kind);
  ~VisualTracker();
  VisualTracker(VisualTracker&&) noexcept;
  VisualTracker& operator=(VisualTracker&&) noexcept;

  TrackerKind kind() const { return kind_; }
  // Starts a fresh OpenCV tracker on `box` in `rgb` (CV_8UC3, RGB order).
  void init(const cv::Mat& rgb, const cv::Rect& box);
  // Follows the box into the next frame; false when the tracker reports a loss.
  // `box` is only written on success.
  bool update(const cv::Mat& rgb, cv::Rect2d& box);

 private:
  struct Backend;  // the OpenCV object: modern cv::Tracker or cv::legacy::Tracker
  // OpenCV trackers expect BGR; converted into this reused buffer (no per-step allocation).
  // ... and, when the tracker works at a reduced scale, area-resized by 1 / scale_.
  const cv::Mat& to_bgr(const cv::Mat& rgb);

  TrackerKind kind_;
  std::unique_ptr<Backend> backend_;
  int scale_ = 1;  // image px per tracker px, fixed at init for the episode (a power of two)
  cv::Mat bgr_;
  cv::Mat small_bgr_;
};

}  // namespace avt
