#include "engine/render/cube_faces.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "engine/image/cv_image.h"

namespace avt {

Eigen::Vector3d cube_face_direction(int face, double s, double t) {
  // The inverse of the GL specification's face selection (table "cube map image selection").
  const double sc = 2.0 * s - 1.0, tc = 2.0 * t - 1.0;
  switch (face) {
    case 0: return {1.0, -tc, -sc};
    case 1: return {-1.0, -tc, sc};
    case 2: return {sc, 1.0, tc};
    case 3: return {sc, -1.0, -tc};
    case 4: return {sc, -tc, 1.0};
    default: return {-sc, -tc, -1.0};
  }
}

std::array<Image8u3, 6> cube_faces_from_equirect(const Image8u3& map, int face_px) {
  const int width = map.width_px(), height = map.height_px();
  // One column of the other side on each edge, so bilinear samples wrap across the date line;
  // the poles' rows repeat.
  cv::Mat padded;
  cv::copyMakeBorder(cv_view(map), padded, 1, 1, 1, 1, cv::BORDER_REPLICATE);
  cv_view(map).col(width - 1).copyTo(padded(cv::Rect(0, 1, 1, height)));
  cv_view(map).col(0).copyTo(padded(cv::Rect(width + 1, 1, 1, height)));
  std::array<Image8u3, 6> faces;
  cv::Mat map_x(face_px, face_px, CV_32F), map_y(face_px, face_px, CV_32F);
  constexpr double kPi = 3.14159265358979323846;
  for (int face = 0; face < 6; ++face) {
    for (int row = 0; row < face_px; ++row)
      for (int col = 0; col < face_px; ++col) {
        const Eigen::Vector3d d = cube_face_direction(face, (col + 0.5) / face_px, (row + 0.5) / face_px).normalized();
        const double lon = std::atan2(d.y(), d.x()), lat = std::asin(d.z());
        // Pixel i's centre is at i + 0.5 in the map, i + 1 in the padded one.
        map_x.at<float>(row, col) = static_cast<float>((lon / (2 * kPi) + 0.5) * width - 0.5 + 1.0);
        map_y.at<float>(row, col) = static_cast<float>((0.5 - lat / kPi) * height - 0.5 + 1.0);
      }
    faces[face].create(face_px, face_px);
    cv::Mat out = cv_view(faces[face]);
    cv::remap(padded, out, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  }
  return faces;
}

}  // namespace avt
