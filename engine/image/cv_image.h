#pragma once
// OpenCV views of engine images, without copies: the bridge for code that uses OpenCV (the
// engine's .cpp files, the PBVS trackers, the studio). Not one of the public engine headers
// (tests/CMakeLists.txt): it is the one place that pairs the engine's types with OpenCV's.
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>

#include "engine/image/image.h"

namespace avt {

template <class T, int Channels>
int cv_type_of() {
  return CV_MAKETYPE(cv::DataType<T>::depth, Channels);
}

// A cv::Mat header over the image's pixels: valid while the image (or a copy of it) lives.
// Writing through it writes the image. OpenCV functions whose output has this size and type
// write in place; give them an image sized with create() first.
template <class T, int Channels>
cv::Mat cv_view(const Image<T, Channels>& image) {
  if (image.empty()) return cv::Mat();
  return cv::Mat(image.height_px(), image.width_px(), cv_type_of<T, Channels>(), image.data(),
                 image.row_stride_bytes());
}

// An image sharing the matrix's pixels (its reference count keeps them alive). Throws
// std::invalid_argument when the matrix's type is not the image's.
template <class ImageT>
ImageT image_from_cv(const cv::Mat& mat) {
  using T = typename ImageT::value_type;
  if (mat.empty()) return ImageT();
  if (mat.type() != cv_type_of<T, ImageT::kChannels>() || mat.dims != 2)
    throw std::invalid_argument("image_from_cv: an OpenCV matrix of type " + std::to_string(mat.type()) +
                                " where type " + std::to_string(cv_type_of<T, ImageT::kChannels>()) +
                                " was expected");
  auto owner = std::make_shared<cv::Mat>(mat);
  return ImageT::wrap(owner, reinterpret_cast<T*>(owner->data), mat.cols, mat.rows, mat.step[0]);
}

inline cv::Rect to_cv(const PixelRect& r) { return cv::Rect(r.x, r.y, r.width, r.height); }
inline PixelRect from_cv(const cv::Rect& r) { return PixelRect{r.x, r.y, r.width, r.height}; }

}  // namespace avt
