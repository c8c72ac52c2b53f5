#include "app/studio/world_textures.h"

namespace avt {

WorldTextures::WorldTextures(const UiGl& gl) : gl_(gl), camera_(gl), depth_(gl), observer_(gl) {}

TextureView WorldTextures::view_of(const UiTexture& texture) {
  return TextureView{texture.id(), texture.size().width, texture.size().height};
}

void WorldTextures::upload(const SimSnapshot& s) {
  camera_.upload(s.camera_rgb);
  depth_.upload(s.depth_color);
  observer_.upload(s.observer_rgb);
  views_.camera = view_of(camera_);
  views_.depth = view_of(depth_);
  views_.observer = view_of(observer_);
}

void WorldTextures::add_thumbnail(const std::string& model, const cv::Mat& rgb) {
  UiTexture& texture = thumbnails_.try_emplace(model, gl_).first->second;
  texture.upload(rgb);
  views_.thumbnails[model] = view_of(texture);
}

void WorldTextures::upload_qmap(const std::vector<cv::Mat>& images) {
  while (qmap_.size() < images.size()) qmap_.emplace_back(gl_);
  views_.qmap.clear();
  for (std::size_t i = 0; i < images.size(); ++i) {
    qmap_[i].upload(images[i]);
    views_.qmap.push_back(view_of(qmap_[i]));
  }
}

}  // namespace avt
