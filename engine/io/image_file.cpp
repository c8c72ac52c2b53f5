#include "engine/io/image_file.h"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "engine/io/atomic_file.h"

namespace avt {

cv::Mat read_image_rgb(const std::filesystem::path& path) {
  int width = 0, height = 0, channels = 0;
  stbi_uc* pixels = stbi_load(path.c_str(), &width, &height, &channels, 3);
  if (!pixels) return {};
  cv::Mat rgb = cv::Mat(height, width, CV_8UC3, pixels).clone();
  stbi_image_free(pixels);
  return rgb;
}

cv::Mat decode_image_rgb(const unsigned char* bytes, std::size_t size) {
  if (size > static_cast<std::size_t>(std::numeric_limits<int>::max())) return {};
  int width = 0, height = 0, channels = 0;
  stbi_uc* pixels = stbi_load_from_memory(bytes, static_cast<int>(size), &width, &height, &channels, 3);
  if (!pixels) return {};
  cv::Mat rgb = cv::Mat(height, width, CV_8UC3, pixels).clone();
  stbi_image_free(pixels);
  return rgb;
}

void write_image_rgb(const cv::Mat& image, const std::filesystem::path& path) {
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 3 && image.channels() != 1))
    throw std::runtime_error("cannot write " + path.string() + ": not an 8-bit RGB or grey image");
  const cv::Mat pixels = image.isContinuous() ? image : image.clone();
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
  const std::filesystem::path partial = partial_path(path);
  const int w = pixels.cols, h = pixels.rows, c = pixels.channels();
  int ok = 0;
  if (extension == ".png") ok = stbi_write_png(partial.c_str(), w, h, c, pixels.data, static_cast<int>(pixels.step));
  else if (extension == ".jpg" || extension == ".jpeg") ok = stbi_write_jpg(partial.c_str(), w, h, c, pixels.data, 95);
  else if (extension == ".bmp") ok = stbi_write_bmp(partial.c_str(), w, h, c, pixels.data);
  else throw std::runtime_error("cannot write " + path.string() + ": use .png, .jpg or .bmp");
  if (!ok) throw std::runtime_error("cannot write " + partial.string());
  std::filesystem::rename(partial, path);
}

}  // namespace avt
