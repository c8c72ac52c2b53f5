#include "engine/io/image_file.h"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <stdexcept>

#include "engine/io/atomic_file.h"

namespace avt {

namespace {

// stb's buffer, freed by stb when the last image sharing it goes.
Image8u3 adopt_stb_pixels(stbi_uc* pixels, int width, int height) {
  if (!pixels) return {};
  std::shared_ptr<void> owner(pixels, [](void* p) { stbi_image_free(p); });
  return Image8u3::wrap(std::move(owner), pixels, width, height, std::size_t(width) * 3);
}

template <class ImageT>
void write_stb_image(const ImageT& image, const std::filesystem::path& path) {
  if (image.empty()) throw std::runtime_error("cannot write " + path.string() + ": the image is empty");
  const ImageT pixels = image.is_packed() ? image : image.clone();
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
  const std::filesystem::path partial = partial_path(path);
  const int w = pixels.width_px(), h = pixels.height_px(), c = ImageT::kChannels;
  int ok = 0;
  if (extension == ".png") ok = stbi_write_png(partial.c_str(), w, h, c, pixels.data(), static_cast<int>(pixels.row_stride_bytes()));
  else if (extension == ".jpg" || extension == ".jpeg") ok = stbi_write_jpg(partial.c_str(), w, h, c, pixels.data(), 95);
  else if (extension == ".bmp") ok = stbi_write_bmp(partial.c_str(), w, h, c, pixels.data());
  else throw std::runtime_error("cannot write " + path.string() + ": use .png, .jpg or .bmp");
  if (!ok) throw std::runtime_error("cannot write " + partial.string());
  std::filesystem::rename(partial, path);
}

}  // namespace

Image8u3 read_image_rgb(const std::filesystem::path& path) {
  int width = 0, height = 0, channels = 0;
  stbi_uc* pixels = stbi_load(path.c_str(), &width, &height, &channels, 3);  // sets the size first
  return adopt_stb_pixels(pixels, width, height);
}

Image8u3 decode_image_rgb(const unsigned char* bytes, std::size_t size) {
  if (size > static_cast<std::size_t>(std::numeric_limits<int>::max())) return {};
  int width = 0, height = 0, channels = 0;
  stbi_uc* pixels = stbi_load_from_memory(bytes, static_cast<int>(size), &width, &height, &channels, 3);
  return adopt_stb_pixels(pixels, width, height);
}

void write_image_rgb(const Image8u3& image, const std::filesystem::path& path) { write_stb_image(image, path); }
void write_image_rgb(const Image8u1& grey, const std::filesystem::path& path) { write_stb_image(grey, path); }

}  // namespace avt
