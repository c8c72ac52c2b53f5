#include "agents/pbvs/frustum_average.h"

#include <cassert>

namespace avt {

std::optional<Eigen::Vector3d> frustum_average(const cv::Mat& depth_m, const cv::Rect& box, const Intrinsics& k) {
  assert(depth_m.type() == CV_32FC1);
  const cv::Rect inside = box & cv::Rect(0, 0, depth_m.cols, depth_m.rows);

  // Eq. 10 is linear in z, so the mean point needs only n, sum z, sum u z and sum v z:
  // x = (u - cx) z / fx averages to (sum u z - cx sum z) / (fx n), and likewise for y.
  long n = 0;
  double sum_z = 0, sum_uz = 0, sum_vz = 0;
  for (int row = inside.y; row < inside.y + inside.height; ++row) {
    const float* z_row = depth_m.ptr<float>(row);
    const double v = row + 0.5;
    for (int col = inside.x; col < inside.x + inside.width; ++col) {
      const double z = z_row[col];
      if (!(z > 0 && z < k.far_m)) continue;
      ++n;
      sum_z += z;
      sum_uz += (col + 0.5) * z;
      sum_vz += v * z;
    }
  }
  if (n == 0) return std::nullopt;

  // The mean of the back-projected points (Eq. 11).
  const double mean_z = sum_z / n;
  return Eigen::Vector3d((sum_uz / n - k.cx * mean_z) / k.fx, (sum_vz / n - k.cy * mean_z) / k.fy, mean_z);
}

}  // namespace avt
