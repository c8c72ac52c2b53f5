#include "agents/pbvs/visual_tracker.h"

#include <algorithm>
#include <cassert>
#include <opencv2/imgproc.hpp>
#include <opencv2/tracking.hpp>
#include <opencv2/tracking/tracking_legacy.hpp>
#include <opencv2/video/tracking.hpp>

namespace avt {

namespace {

// Spec names, in TrackerKind order.
constexpr const char* kTrackerNames[] = {"kcf", "csrt", "mosse", "mil"};

// KCF's cost grows with the box's area: its search window is 2.5 times the box, and OpenCV
// halves the image only once, for boxes above 80 x 80 px. A target filling a third of the
// image at r* (90-200 px) then runs at about 240 Hz. KCF keeps the box's size fixed for the
// whole episode anyway, so the episode's working scale is chosen once, at init: the image is
// area-averaged by a power of two until the box is at most this many tracker px.
constexpr int kKcfMaxBoxArea = 48 * 48;  // tracker px^2

int working_scale(TrackerKind kind, const cv::Rect& box) {
  int scale = 1;
  if (kind != TrackerKind::Kcf) return scale;
  while (box.area() > kKcfMaxBoxArea * scale * scale) scale *= 2;
  return scale;
}

// A box in image px <-> tracker px: one multiplication by the working scale (or its inverse).
cv::Rect2d scaled(const cv::Rect2d& box, double factor) {
  return {box.x * factor, box.y * factor, box.width * factor, box.height * factor};
}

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
  if (scale_ == 1) return bgr_;
  cv::resize(bgr_, small_bgr_, cv::Size(bgr_.cols / scale_, bgr_.rows / scale_), 0, 0, cv::INTER_AREA);
  return small_bgr_;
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
  scale_ = working_scale(kind_, box);
  const cv::Mat& bgr = to_bgr(rgb);
  const cv::Rect scaled(box.x / scale_, box.y / scale_, std::max(1, box.width / scale_),
                        std::max(1, box.height / scale_));
  if (backend_->modern) {
    backend_->modern->init(bgr, scaled);
  } else {
    backend_->legacy->init(bgr, cv::Rect2d(scaled));
  }
}

bool VisualTracker::update(const cv::Mat& rgb, cv::Rect2d& box) {
  assert(backend_->modern || backend_->legacy);
  const cv::Mat& bgr = to_bgr(rgb);
  if (backend_->modern) {
    cv::Rect found;
    if (!backend_->modern->update(bgr, found)) return false;
    box = scaled(found, scale_);
    return true;
  }
  cv::Rect2d found = scaled(box, 1.0 / scale_);
  if (!backend_->legacy->update(bgr, found)) return false;
  box = scaled(found, scale_);
  return true;
}

}  // namespace avt
