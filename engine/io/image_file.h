#pragma once
// Reading and writing image files through stb_image (Debian's libstb): PNG, JPEG, BMP, TGA
// in; PNG, JPEG, BMP out. Not OpenCV's imgcodecs: Debian builds it against GDAL, which brings
// about 140 libraries and 0.2 s of start-up to every process that links it.
#include <filesystem>
#include <opencv2/core.hpp>

namespace avt {

// In the engine's channel order (RGB, as observations and textures are), which is stb's own,
// so no conversion runs on either side.

// RGB, CV_8UC3; empty when the file is missing or cannot be decoded.
cv::Mat read_image_rgb(const std::filesystem::path& path);
// The same from an encoded image in memory (a texture embedded in a mesh file).
cv::Mat decode_image_rgb(const unsigned char* bytes, std::size_t size);
// RGB CV_8UC3 (or grey CV_8UC1) in, format from the extension (.png, .jpg/.jpeg, .bmp).
// Written atomically (temporary name, then rename); throws std::runtime_error on failure.
void write_image_rgb(const cv::Mat& image, const std::filesystem::path& path);

}  // namespace avt
