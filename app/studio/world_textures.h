#pragma once
// The world images of the latest snapshot and the library thumbnails, as UI textures.
#include <map>
#include <string>
#include <vector>

#include "app/studio/gl/ui_texture.h"
#include "app/studio/panels/panel_context.h"
#include "app/studio/sim/sim_snapshot.h"

namespace avt {

class WorldTextures {
 public:
  explicit WorldTextures(const UiGl& gl);
  // Re-uploads the camera, depth and observer images of a new snapshot.
  void upload(const SimSnapshot& snapshot);
  void add_thumbnail(const std::string& model, const cv::Mat& rgb);
  // The Study panel's spatial Q maps (app/studio/study/qmap_images.h), RGB.
  void upload_qmap(const std::vector<cv::Mat>& images);
  const StudioTextures& views() const { return views_; }

 private:
  static TextureView view_of(const UiTexture& texture);

  const UiGl& gl_;
  UiTexture camera_;
  UiTexture depth_;
  UiTexture observer_;
  std::map<std::string, UiTexture> thumbnails_;
  std::vector<UiTexture> qmap_;
  StudioTextures views_;
};

}  // namespace avt
