#include "texture_atlas.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

namespace avt::assets {

Eigen::Vector2d UvRect::at(double s, double t) const {
  return {uLeft + s * (uRight - uLeft), vTop + t * (vBottom - vTop)};
}

TextureAtlas::TextureAtlas(int width, int height)
    : image_(height, width, CV_8UC3, cv::Scalar(128, 128, 128)) {
  white_ = allocate(kWhiteSize, kWhiteSize);
  view(white_).setTo(cv::Scalar(255, 255, 255));
}

Region TextureAtlas::allocate(int width, int height) {
  // Shelf packing: fill the current row left to right, open a new row when it is full.
  const int paddedW = width + 2 * kGutter;
  const int paddedH = height + 2 * kGutter;
  if (shelfX_ + paddedW > image_.cols) {
    shelfY_ += shelfHeight_;
    shelfX_ = 0;
    shelfHeight_ = 0;
  }
  if (paddedW > image_.cols || shelfY_ + paddedH > image_.rows) {
    throw std::runtime_error("texture atlas " + std::to_string(image_.cols) + "x" +
                             std::to_string(image_.rows) + " px is full, cannot fit " +
                             std::to_string(width) + "x" + std::to_string(height));
  }
  Region region;
  region.pixels = cv::Rect(shelfX_ + kGutter, shelfY_ + kGutter, width, height);
  shelfX_ += paddedW;
  shelfHeight_ = std::max(shelfHeight_, paddedH);

  // Address texel centres so sampling at a region's edge never reaches the gutter.
  const double w = image_.cols, h = image_.rows;
  const cv::Rect& p = region.pixels;
  region.uv.uLeft = (p.x + 0.5) / w;
  region.uv.uRight = (p.x + p.width - 0.5) / w;
  region.uv.vTop = 1.0 - (p.y + 0.5) / h;
  region.uv.vBottom = 1.0 - (p.y + p.height - 0.5) / h;
  regions_.push_back(region);
  return region;
}

void TextureAtlas::bleedGutters() {
  for (const Region& region : regions_) {
    // Replicate the region's edge texels over its padded rectangle.
    cv::Mat padded;
    cv::copyMakeBorder(image_(region.pixels), padded, kGutter, kGutter, kGutter, kGutter,
                       cv::BORDER_REPLICATE);
    const cv::Rect outer(region.pixels.x - kGutter, region.pixels.y - kGutter, padded.cols,
                         padded.rows);
    padded.copyTo(image_(outer));
  }
}

}  // namespace avt::assets
