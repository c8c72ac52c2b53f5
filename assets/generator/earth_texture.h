// The Earth's procedural albedo map for the renderer's background (engine/render/earth_background.h).
//
// Equirectangular: column x spans longitude [-180 + 360 x / W, -180 + 360 (x + 1) / W) deg,
// row y latitude from +90 (row 0, north) down to -90. Oceans, continents with vegetation,
// deserts and ice caps, and clouds on top, all from seeded 3-D value noise on the unit
// sphere, so the map has no seam at the date line and no pinching at the poles.
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>

namespace avt::assets {

// W x W/2 pixels, BGR (OpenCV's order). Byte-identical on every run.
cv::Mat buildEarthTexture(int width_px);
// Writes OUT/earth/earth.png (1024 x 512).
void writeEarthTexture(const std::filesystem::path& out);

}  // namespace avt::assets
