// Equirectangular map to cube faces (engine/render/cube_faces.h).
#include <gtest/gtest.h>

#include <cmath>

#include "engine/render/cube_faces.h"

namespace avt {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The GL specification's face selection: the major axis picks the face, then (s, t).
void gl_face_of(const Eigen::Vector3d& d, int& face, double& s, double& t) {
  const Eigen::Vector3d a = d.cwiseAbs();
  double sc, tc, ma;
  if (a.x() >= a.y() && a.x() >= a.z()) {
    face = d.x() > 0 ? 0 : 1, ma = a.x(), sc = d.x() > 0 ? -d.z() : d.z(), tc = -d.y();
  } else if (a.y() >= a.z()) {
    face = d.y() > 0 ? 2 : 3, ma = a.y(), sc = d.x(), tc = d.y() > 0 ? d.z() : -d.z();
  } else {
    face = d.z() > 0 ? 4 : 5, ma = a.z(), sc = d.z() > 0 ? d.x() : -d.x(), tc = -d.y();
  }
  s = (sc / ma + 1) / 2, t = (tc / ma + 1) / 2;
}

TEST(CubeFaces, DirectionsInvertGlsFaceSelection) {
  for (int face = 0; face < 6; ++face)
    for (double s : {0.1, 0.5, 0.83})
      for (double t : {0.2, 0.5, 0.9}) {
        int back_face;
        double back_s, back_t;
        gl_face_of(cube_face_direction(face, s, t), back_face, back_s, back_t);
        EXPECT_EQ(back_face, face);
        EXPECT_NEAR(back_s, s, 1e-12);
        EXPECT_NEAR(back_t, t, 1e-12);
      }
}

// A map whose red encodes longitude and green latitude: each face texel holds the colour of
// its direction's longitude and latitude (away from the date line, where red wraps).
TEST(CubeFaces, TexelsCarryTheirDirectionsLongitudeAndLatitude) {
  Image8u3 map(720, 360);
  for (int y = 0; y < 360; ++y)
    for (int x = 0; x < 720; ++x) {
      map.at(y, x, 0) = static_cast<unsigned char>(x * 255 / 719);
      map.at(y, x, 1) = static_cast<unsigned char>(y * 255 / 359);
    }
  const auto faces = cube_faces_from_equirect(map, 64);
  int checked = 0;
  for (int face = 0; face < 6; ++face)
    for (int row = 2; row < 64; row += 7)
      for (int col = 2; col < 64; col += 7) {
        const Eigen::Vector3d d = cube_face_direction(face, (col + 0.5) / 64, (row + 0.5) / 64).normalized();
        const double lon = std::atan2(d.y(), d.x()), lat = std::asin(d.z());
        if (std::abs(lon) > 0.95 * kPi) continue;
        const double x = (lon / (2 * kPi) + 0.5) * 720 - 0.5, y = (0.5 - lat / kPi) * 360 - 0.5;
        EXPECT_NEAR(faces[face].at(row, col, 0), std::clamp(x, 0.0, 719.0) * 255 / 719, 1.5) << face << " " << row << " " << col;
        EXPECT_NEAR(faces[face].at(row, col, 1), std::clamp(y, 0.0, 359.0) * 255 / 359, 1.5) << face << " " << row << " " << col;
        ++checked;
      }
  EXPECT_GT(checked, 300);
}

// Across the date line the samples blend both edges of the map, not the map's middle.
TEST(CubeFaces, DateLineWraps) {
  Image8u3 map(64, 32);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 64; ++x) map.at(y, x, 0) = (x == 0 || x == 63) ? 200 : 0;
  const auto faces = cube_faces_from_equirect(map, 32);
  // Face -x looks at longitude 180 deg: its middle column sits on the date line.
  EXPECT_GT(faces[1].at(16, 16, 0), 150);
  EXPECT_GT(faces[1].at(16, 15, 0), 100);
}

}  // namespace
}  // namespace avt
