#pragma once
// The engine's image: a dense H x W grid of pixels of `Channels` values of T, row-major with
// interleaved channels. Public engine headers carry this type, not cv::Mat, so that layers
// above (and the Python module) compile without OpenCV; code that does use OpenCV views the
// same pixels through engine/image/cv_image.h, without a copy.
//
// Copies share pixels, as cv::Mat's do: an observation is a view of the environment's buffer,
// valid until the next step. clone() makes an owner of its own.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>

namespace avt {

template <class T, int Channels>
class Image {
 public:
  using value_type = T;
  static constexpr int kChannels = Channels;

  Image() = default;
  Image(int width_px, int height_px) { create(width_px, height_px); }

  // Shares `data`, kept alive by `owner` (an OpenCV matrix, a NumPy array...): rows are
  // `row_stride_bytes` apart.
  static Image wrap(std::shared_ptr<void> owner, T* data, int width_px, int height_px,
                    std::size_t row_stride_bytes) {
    Image image;
    image.owner_ = std::move(owner);
    image.data_ = data;
    image.width_ = width_px;
    image.height_ = height_px;
    image.row_stride_ = row_stride_bytes;
    return image;
  }

  // Zero-filled pixels of this size. Keeps the buffer when the size is already this, so a
  // frame buffer is allocated once (and views of it see the next frame, as with cv::Mat).
  void create(int width_px, int height_px) {
    if (width_px < 0 || height_px < 0) throw std::invalid_argument("Image::create: negative size");
    if (data_ != nullptr && width_px == width_ && height_px == height_) return;
    const std::size_t count = std::size_t(width_px) * std::size_t(height_px) * Channels;
    std::shared_ptr<T[]> pixels(new T[count]());
    data_ = pixels.get();
    owner_ = std::move(pixels);
    width_ = width_px;
    height_ = height_px;
    row_stride_ = std::size_t(width_px) * Channels * sizeof(T);
  }

  void release() { *this = Image(); }

  // A deep copy, packed (no row padding).
  Image clone() const {
    Image copy;
    if (empty()) return copy;
    copy.create(width_, height_);
    for (int y = 0; y < height_; ++y) std::copy(row(y), row(y) + width_ * Channels, copy.row(y));
    return copy;
  }

  int width_px() const { return width_; }
  int height_px() const { return height_; }
  bool empty() const { return data_ == nullptr || width_ == 0 || height_ == 0; }
  std::size_t row_stride_bytes() const { return row_stride_; }
  bool is_packed() const { return row_stride_ == std::size_t(width_) * Channels * sizeof(T); }
  std::size_t value_count() const { return std::size_t(width_) * std::size_t(height_) * Channels; }

  // Shallow constness, as a view's: a const Image still points at writable pixels.
  T* data() const { return data_; }
  T* row(int y) const { return reinterpret_cast<T*>(reinterpret_cast<std::byte*>(data_) + std::size_t(y) * row_stride_); }
  T& at(int y, int x, int channel = 0) const { return row(y)[std::size_t(x) * Channels + std::size_t(channel)]; }
  // Who keeps the pixels alive (for views handed to other owners, such as NumPy).
  const std::shared_ptr<void>& owner() const { return owner_; }

 private:
  std::shared_ptr<void> owner_;
  T* data_ = nullptr;
  int width_ = 0;              // px
  int height_ = 0;             // px
  std::size_t row_stride_ = 0; // bytes from one row to the next
};

// Writes the pixels to `out` packed, row after row (value_count() values): for buffers that
// others own, such as NumPy arrays.
template <class T, int Channels>
void copy_packed(const Image<T, Channels>& image, T* out) {
  const std::size_t row_values = std::size_t(image.width_px()) * Channels;
  for (int y = 0; y < image.height_px(); ++y) std::copy(image.row(y), image.row(y) + row_values, out + y * row_values);
}

// Named by layout, as OpenCV's types are (CV_8UC3...); each field says what its values mean.
using Image8u3 = Image<std::uint8_t, 3>;  // three bytes per pixel: colour, RGB unless a name says BGR
using Image8u1 = Image<std::uint8_t, 1>;  // one byte per pixel: grey, or object ids
using Image32f1 = Image<float, 1>;        // one float per pixel: metres, or window depth
using Image32f3 = Image<float, 3>;        // three floats per pixel: sums of colour
using Image8u4 = Image<std::uint8_t, 4>;  // colour plus a fourth byte (the read-back's id)

// A pixel rectangle: columns [x, x + width), rows [y, y + height).
struct PixelRect {
  int x = 0;       // px, left column
  int y = 0;       // px, top row
  int width = 0;   // px
  int height = 0;  // px
  bool empty() const { return width <= 0 || height <= 0; }
  int area() const { return empty() ? 0 : width * height; }
  // Spelt out, not defaulted: the LibTorch module compiles as C++17 (agents/CMakeLists.txt).
  bool operator==(const PixelRect& o) const { return x == o.x && y == o.y && width == o.width && height == o.height; }
};

}  // namespace avt
