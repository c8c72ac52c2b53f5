// One texture atlas per model: every material of a model samples this single PNG.
//
// The renderer binds exactly one texture per model and multiplies it by each material's Kd,
// so every part must map its UVs into a region of this atlas. Regions are packed on shelves
// with a gutter around each; bleedGutters() copies edge texels outwards so bilinear filtering
// (and the first mip levels) never mixes neighbouring regions.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

namespace avt::assets {

// A region of the atlas in OBJ texture coordinates (u right, v up, both in [0, 1]).
struct UvRect {
  double uLeft = 0.0;    // u of the region's left texel centre
  double uRight = 1.0;   // u of the region's right texel centre
  double vTop = 1.0;     // v of the region's top texel centre (image row 0 is the top)
  double vBottom = 0.0;  // v of the region's bottom texel centre

  // OBJ uv of a point given in region-local image coordinates: s in [0, 1] runs left to
  // right, t in [0, 1] runs top to bottom (as in the painted image).
  Eigen::Vector2d at(double s, double t) const;
};

// A packed region: where to paint it (pixels) and how to address it (uv).
struct Region {
  cv::Rect pixels;  // px, in the atlas image
  UvRect uv;
};

class TextureAtlas {
 public:
  // Padding on each side of a region, px. Four texels keep neighbours apart down to the
  // third mip level the renderer samples with trilinear filtering.
  static constexpr int kGutter = 4;
  // Edge of the white region reserved first, at the top-left, px.
  static constexpr int kWhiteSize = 8;

  // An empty atlas of width x height px (BGR, 8 bit), with a small white region reserved.
  TextureAtlas(int width, int height);

  // Reserves a width x height px region; throws std::runtime_error when the atlas is full.
  Region allocate(int width, int height);
  // White region for parts whose colour comes from Kd alone.
  const Region& white() const { return white_; }
  // Writable view of a region's pixels, for the painters.
  cv::Mat view(const Region& region) { return image_(region.pixels); }
  // Copies every region's border texels into its gutter; call once after painting.
  void bleedGutters();

  const cv::Mat& image() const { return image_; }

 private:
  cv::Mat image_;                // CV_8UC3, BGR
  std::vector<Region> regions_;  // every allocated region, for bleedGutters()
  Region white_;
  int shelfX_ = 0;       // px, next free column on the current shelf
  int shelfY_ = 0;       // px, top row of the current shelf
  int shelfHeight_ = 0;  // px, tallest padded region on the current shelf
};

}  // namespace avt::assets
