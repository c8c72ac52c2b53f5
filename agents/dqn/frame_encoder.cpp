#include "agents/dqn/frame_encoder.h"

#include <opencv2/imgproc.hpp>

#include "engine/image/cv_image.h"

namespace avt {

void FrameEncoder::encode(const Observation& observation, Frame& frame) const {
  const int side = spec_.resolution_px;
  const int plane = side * side;
  frame.resize(spec_.frame_bytes());

  // A camera that already renders the network's size (camera.supersample averages a larger
  // render down inside the engine) is read as it is, with no resize and no copy.
  const bool native = observation.rgb.width_px() == side && observation.rgb.height_px() == side;

  // Colour: resize, then split the interleaved RGB into the first three planes.
  cv::Mat rgb_small = cv_view(observation.rgb);
  if (!native) cv::resize(cv_view(observation.rgb), rgb_small, cv::Size(side, side), 0, 0, cv::INTER_AREA);
  cv::Mat planes[3] = {cv::Mat(side, side, CV_8UC1, frame.data()), cv::Mat(side, side, CV_8UC1, frame.data() + plane),
                       cv::Mat(side, side, CV_8UC1, frame.data() + 2 * plane)};
  cv::split(rgb_small, planes);
  if (spec_.input != QInput::Rgbd) return;

  // Depth: metres / far clip -> [0, 1] -> 0..255 in the fourth plane (0 = nothing in range).
  cv::Mat depth_small = cv_view(observation.depth_m);
  if (!native) cv::resize(cv_view(observation.depth_m), depth_small, cv::Size(side, side), 0, 0, cv::INTER_AREA);
  cv::Mat depth_plane(side, side, CV_8UC1, frame.data() + 3 * plane);
  depth_small.convertTo(depth_plane, CV_8UC1, 255.0 / spec_.depth_far_m);  // saturates at 255
}

}  // namespace avt
