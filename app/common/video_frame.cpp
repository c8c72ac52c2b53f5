#include "app/common/video_frame.h"

#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "engine/image/cv_image.h"

namespace avt {

void compose_video_frame(const Image8u3& camera_rgb, const Image8u3& observer_rgb, const FrameOverlay& overlay,
                         Image8u3& out_bgr_image) {
  const int side = observer_rgb.height_px();
  out_bgr_image.create(2 * side, side);
  cv::Mat out_bgr = cv_view(out_bgr_image);
  cv::Mat left = out_bgr(cv::Rect(0, 0, side, side));
  cv::Mat right = out_bgr(cv::Rect(side, 0, side, side));
  // Nearest-neighbour keeps the camera's real pixels visible at the larger size.
  cv::Mat scaled;
  cv::resize(cv_view(camera_rgb), scaled, cv::Size(side, side), 0, 0, cv::INTER_NEAREST);
  cv::cvtColor(scaled, left, cv::COLOR_RGB2BGR);
  cv::cvtColor(cv_view(observer_rgb), right, cv::COLOR_RGB2BGR);
  // Crosshair at the optical centre, where r* projects.
  const cv::Point centre(side / 2, side / 2);
  const cv::Scalar cross_colour(90, 200, 90);
  cv::line(left, centre - cv::Point(8, 0), centre + cv::Point(8, 0), cross_colour, 1);
  cv::line(left, centre - cv::Point(0, 8), centre + cv::Point(0, 8), cross_colour, 1);
  cv::line(out_bgr, cv::Point(side, 0), cv::Point(side, side), cv::Scalar(80, 80, 80), 1);

  char text[128];
  std::snprintf(text, sizeof text, "step %d  r %+.2f  e %.2f m  %s", overlay.step, overlay.reward, overlay.error_m,
                overlay.in_view ? "in view" : "LOST");
  const cv::Scalar text_colour = overlay.in_view ? cv::Scalar(230, 230, 230) : cv::Scalar(60, 60, 255);
  cv::putText(out_bgr, text, cv::Point(8, 18), cv::FONT_HERSHEY_SIMPLEX, 0.5, text_colour, 1, cv::LINE_AA);
  cv::putText(out_bgr, "chaser camera | agent " + overlay.agent, cv::Point(8, side - 10),
              cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(200, 200, 200), 1, cv::LINE_AA);
  cv::putText(out_bgr, "observer", cv::Point(side + 8, side - 10), cv::FONT_HERSHEY_SIMPLEX, 0.45,
              cv::Scalar(200, 200, 200), 1, cv::LINE_AA);
}

}  // namespace avt
