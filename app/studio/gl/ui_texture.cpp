#include "app/studio/gl/ui_texture.h"

#include <cassert>
#include <cstdint>

namespace avt {

UiTexture::UiTexture(const UiGl& gl) : gl_(&gl), texture_(make_ui_texture(gl)) {
  gl.BindTexture(GL_TEXTURE_2D, texture_.get());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

void UiTexture::upload(const cv::Mat& rgb) {
  if (rgb.empty()) return;
  assert(rgb.type() == CV_8UC3);
  // GL reads tightly packed rows; a view into a larger image is copied first.
  const cv::Mat packed = rgb.isContinuous() ? rgb : rgb.clone();
  const UiGl& gl = *gl_;
  gl.BindTexture(GL_TEXTURE_2D, texture_.get());
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // Same size: update in place; otherwise re-specify the storage.
  if (packed.size() == size_) {
    gl.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, packed.cols, packed.rows, GL_RGB, GL_UNSIGNED_BYTE, packed.data);
  } else {
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, packed.cols, packed.rows, 0, GL_RGB, GL_UNSIGNED_BYTE, packed.data);
    size_ = packed.size();
  }
}

ImTextureID UiTexture::id() const {
  return reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(texture_.get()));
}

}  // namespace avt
