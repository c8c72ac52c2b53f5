#include "engine/render/supersample.h"

#include <cstdint>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "engine/image/cv_image.h"

namespace avt {

void average_down(const CameraImages& fine, int factor, CameraImages& out) {
  const int w = fine.rgb.width_px() / factor, h = fine.rgb.height_px() / factor;
  if (factor < 1 || w * factor != fine.rgb.width_px() || h * factor != fine.rgb.height_px())
    throw std::invalid_argument("average_down: the factor must divide the image size");
  // Sized first, so that OpenCV writes into the images' own buffers.
  out.rgb.create(w, h);
  out.depth_m.create(w, h);
  out.mask.create(w, h);
  cv::Mat rgb = cv_view(out.rgb), depth = cv_view(out.depth_m);
  cv::resize(cv_view(fine.rgb), rgb, rgb.size(), 0, 0, cv::INTER_AREA);
  cv::resize(cv_view(fine.depth_m), depth, depth.size(), 0, 0, cv::INTER_AREA);
  // The centre sample of each block (the lower-right of the middle four when factor is even).
  const int centre = factor / 2;
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* row = fine.mask.row(y * factor + centre);
    std::uint8_t* dst = out.mask.row(y);
    for (int x = 0; x < w; ++x) dst[x] = row[x * factor + centre];
  }
}

}  // namespace avt
