#include "earth_texture.h"

#include <algorithm>
#include <cmath>

#include "atomic_file.h"
#include "noise.h"
#include "rng.h"

namespace avt::assets {

namespace {

constexpr double kPi = 3.14159265358979323846;

double smoothstep(double edge0, double edge1, double x) {
  const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// Colours are RGB in [0, 1], roughly the albedo a camera sees under a full sun.
Eigen::Vector3d mix(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t) { return a + (b - a) * t; }

// One noise field per feature, each seeded from its own name.
struct EarthNoise {
  ValueNoise continents{Rng("earth.continents").raw()};
  ValueNoise moisture{Rng("earth.moisture").raw()};
  ValueNoise clouds{Rng("earth.clouds").raw()};
  ValueNoise warp{Rng("earth.warp").raw()};
};

// Surface (no clouds) at unit-sphere point p, latitude lat (rad).
Eigen::Vector3d surface(const EarthNoise& noise, const Eigen::Vector3d& p, double lat) {
  // Elevation: continents where the large-scale field rises above sea level (about 30 % land).
  const double elevation = noise.continents.fbm(p * 1.4, 7) - 0.07;
  const double polar = std::abs(lat) * 180.0 / kPi + 6.0 * noise.moisture.at(p * 5.0);
  if (elevation < 0) {
    const Eigen::Vector3d deep(0.02, 0.07, 0.20), shallow(0.07, 0.25, 0.38);
    const Eigen::Vector3d water = mix(deep, shallow, smoothstep(-0.08, 0.0, elevation));
    return mix(water, Eigen::Vector3d(0.85, 0.88, 0.92), smoothstep(77.0, 80.0, polar));  // sea ice
  }
  // Vegetation where it is wet, desert where it is dry (more of it in the subtropics).
  const double subtropic = std::exp(-std::pow((std::abs(lat) * 180.0 / kPi - 25.0) / 12.0, 2.0));
  const double wet = noise.moisture.fbm(p * 3.0, 6) + 0.25 - 0.45 * subtropic;
  const Eigen::Vector3d forest(0.10, 0.22, 0.07), grass(0.28, 0.36, 0.16), desert(0.66, 0.55, 0.36);
  Eigen::Vector3d land = mix(desert, grass, smoothstep(-0.10, 0.10, wet));
  land = mix(land, forest, smoothstep(0.10, 0.35, wet));
  // Mountain ranges: ridges of finer noise where the land is high.
  const double ridge = 1.0 - std::abs(noise.warp.fbm(p * 9.0, 5));
  land = mix(land, Eigen::Vector3d(0.40, 0.36, 0.32), smoothstep(0.75, 0.95, ridge) * smoothstep(0.12, 0.25, elevation));
  return mix(land, Eigen::Vector3d(0.92, 0.94, 0.96), smoothstep(68.0, 72.0, polar));  // ice
}

// Cloud cover in [0, 1]: domain-warped noise, stretched east-west, thicker at mid-latitudes
// and along the equator, thinner over the subtropics.
double cloud_cover(const EarthNoise& noise, const Eigen::Vector3d& p, double lat) {
  const Eigen::Vector3d warp(noise.warp.fbm(p * 2.0, 4), noise.warp.fbm(p * 2.0 + Eigen::Vector3d(5.2, 1.3, 7.1), 4),
                             noise.warp.fbm(p * 2.0 + Eigen::Vector3d(2.8, 9.4, 3.6), 4));
  const Eigen::Vector3d q = Eigen::Vector3d(p.x() * 3.0, p.y() * 3.0, p.z() * 6.0) + 0.8 * warp;
  const double deg = std::abs(lat) * 180.0 / kPi;
  const double belt = 0.12 * std::exp(-std::pow(deg / 8.0, 2.0)) + 0.15 * std::exp(-std::pow((deg - 55.0) / 15.0, 2.0)) -
                      0.10 * std::exp(-std::pow((deg - 25.0) / 10.0, 2.0));
  return smoothstep(0.05, 0.40, noise.clouds.fbm(q, 6) + belt);
}

}  // namespace

cv::Mat buildEarthTexture(int width_px) {
  const int height_px = width_px / 2;
  const EarthNoise noise;
  cv::Mat image(height_px, width_px, CV_8UC3);
  for (int y = 0; y < height_px; ++y) {
    const double lat = kPi / 2 - (y + 0.5) * kPi / height_px;
    for (int x = 0; x < width_px; ++x) {
      const double lon = -kPi + (x + 0.5) * 2.0 * kPi / width_px;
      const Eigen::Vector3d p(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
      const Eigen::Vector3d rgb = mix(surface(noise, p, lat), Eigen::Vector3d(0.90, 0.91, 0.93), 0.92 * cloud_cover(noise, p, lat));
      cv::Vec3b& pixel = image.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c) pixel[2 - c] = static_cast<unsigned char>(std::lround(std::clamp(rgb[c], 0.0, 1.0) * 255.0));
    }
  }
  return image;
}

void writeEarthTexture(const std::filesystem::path& out) {
  std::filesystem::create_directories(out / "earth");
  writePngAtomically(out / "earth" / "earth.png", buildEarthTexture(1024));
}

}  // namespace avt::assets
