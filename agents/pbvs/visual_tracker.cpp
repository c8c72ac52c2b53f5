#include "agents/pbvs/visual_tracker.h"

#include <cassert>
#include <opencv2/imgproc.hpp>
#include <opencv2/tracking.hpp>
#include <opencv2/tracking/tracking_legacy.hpp>
#include <opencv2/video/tracking.hpp>

namespace avt {

namespace {

// Spec names, in TrackerKind order.
constexpr const char* kTrackerNames[] = {"kcf", "csrt", "mosse", "mil"};

}  // namespace

std::optional<TrackerKind> tracker_kind_from_name(const std::string& name) {
  for (int i = 0; i < 4; ++i)
    if (name == kTrackerNames[i]) return static_cast<TrackerKind>(i);
  return std::nullopt;
}

const char* to_string(TrackerKind kind) { return kTrackerNames[static_cast<int>(kind)]; }

// MOSSE exists only in the legacy API (Rect2d boxes); the other three in the modern one (Rect).
struct VisualTracker::Backend {
  cv::Ptr<cv::Tracker> modern;
  cv::Ptr<cv::legacy::Tracker> legacy;
};

VisualTracker::VisualTracker(TrackerKind kind) : kind_(kind), backend_(std::make_unique<Backend>()) {}
VisualTracker::~VisualTracker() = default;
VisualTracker::VisualTracker(VisualTracker&&) noexcept = default;
VisualTracker& VisualTracker::operator=(VisualTracker&&) noexcept = default;

const cv::Mat& VisualTracker::to_bgr(const cv::Mat& rgb) {
  assert(rgb.type() == CV_8UC3);
  cv::cvtColor(rgb, bgr_, cv::COLOR_RGB2BGR);
  return bgr_;
}

void VisualTracker::init(const cv::Mat& rgb, const cv::Rect& box) {
  // A fresh OpenCV object per episode: no state carries over from the previous one.
  *backend_ = Backend{};
  switch (kind_) {
    case TrackerKind::Kcf: backend_->modern = cv::TrackerKCF::create(); break;
    case TrackerKind::Csrt: backend_->modern = cv::TrackerCSRT::create(); break;
    case TrackerKind::Mil: backend_->modern = cv::TrackerMIL::create(); break;
    case TrackerKind::Mosse: backend_->legacy = cv::legacy::TrackerMOSSE::create(); break;
  }
  const cv::Mat& bgr = to_bgr(rgb);
  if (backend_->modern) {
    backend_->modern->init(bgr, box);
  } else {
    backend_->legacy->init(bgr, cv::Rect2d(box));
  }
}

bool VisualTracker::update(const cv::Mat& rgb, cv::Rect2d& box) {
  assert(backend_->modern || backend_->legacy);
  const cv::Mat& bgr = to_bgr(rgb);
  if (backend_->modern) {
    cv::Rect found;
    if (!backend_->modern->update(bgr, found)) return false;
    box = found;
    return true;
  }
  cv::Rect2d found = box;
  if (!backend_->legacy->update(bgr, found)) return false;
  box = found;
  return true;
}

}  // namespace avt
