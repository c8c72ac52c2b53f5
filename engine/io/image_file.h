#pragma once
// Reading and writing image files through stb_image (Debian's libstb): PNG, JPEG, BMP, TGA
// in; PNG, JPEG, BMP out. Not OpenCV's imgcodecs: Debian builds it against GDAL, which brings
// about 140 libraries and 0.2 s of start-up to every process that links it.
#include <filesystem>

#include "engine/image/image.h"

namespace avt {

// In the engine's channel order (RGB, as observations and textures are), which is stb's own,
// so no conversion runs on either side.

// RGB; empty when the file is missing or cannot be decoded.
Image8u3 read_image_rgb(const std::filesystem::path& path);
// The same from an encoded image in memory (a texture embedded in a mesh file).
Image8u3 decode_image_rgb(const unsigned char* bytes, std::size_t size);
// RGB (or grey) in, format from the extension (.png, .jpg/.jpeg, .bmp). Written atomically
// (temporary name, then rename); throws std::runtime_error on failure.
void write_image_rgb(const Image8u3& image, const std::filesystem::path& path);
void write_image_rgb(const Image8u1& grey, const std::filesystem::path& path);

}  // namespace avt
