#include "engine/sensors/depth_model.h"

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "engine/sensors/noise_field.h"
#include "engine/sensors/row_stripes.h"

namespace avt {

namespace {

// The back-projection of a frame, factored: the point at pixel (x, y) with depth z is
// z (ray_x[x], ray_y[y], 1), so a frame needs W + H divisions, not one per point.
struct PixelRays {
  std::vector<float> ray_x, ray_y;  // unitless, (x + 0.5 - cx) / fx and (y + 0.5 - cy) / fy
  PixelRays(const Intrinsics& k, int w, int h)
      : ray_x(static_cast<std::size_t>(w)), ray_y(static_cast<std::size_t>(h)) {
    for (int x = 0; x < w; ++x) ray_x[x] = static_cast<float>((x + 0.5 - k.cx) / k.fx);
    for (int y = 0; y < h; ++y) ray_y[y] = static_cast<float>((y + 0.5 - k.cy) / k.fy);
  }
};

// The point seen at pixel (x, y), or none without a return (or outside the frame).
bool pixel_point(const PixelRays& rays, const Image32f1& depth_m, int x, int y, Eigen::Vector3f& p_C_m) {
  if (x < 0 || y < 0 || x >= depth_m.width_px() || y >= depth_m.height_px()) return false;
  const float z = depth_m.at(y, x);
  if (!(z > 0)) return false;
  p_C_m = {z * rays.ray_x[x], z * rays.ray_y[y], z};
  return true;
}

// The surface's tangent along one image axis at p: central difference, or one-sided.
bool tangent(const PixelRays& rays, const Image32f1& depth_m, int x, int y, int dx, int dy, const Eigen::Vector3f& p,
             Eigen::Vector3f& t) {
  Eigen::Vector3f before, after;
  const bool has_before = pixel_point(rays, depth_m, x - dx, y - dy, before);
  const bool has_after = pixel_point(rays, depth_m, x + dx, y + dy, after);
  if (has_before && has_after) t = after - before;
  else if (has_after) t = after - p;
  else if (has_before) t = p - before;
  else return false;
  return true;
}

// The (unnormalised) surface normal at a pixel with a return, and its point; false when the
// neighbours give none.
bool surface_normal(const PixelRays& rays, const Image32f1& depth_m, int x, int y, Eigen::Vector3f& p,
                    Eigen::Vector3f& normal) {
  Eigen::Vector3f t_u, t_v;
  if (!pixel_point(rays, depth_m, x, y, p)) return false;
  if (!tangent(rays, depth_m, x, y, 1, 0, p, t_u) || !tangent(rays, depth_m, x, y, 0, 1, p, t_v)) return false;
  normal = t_u.cross(t_v);
  return normal.squaredNorm() > 0;
}

// surface_normal's central differences for a pixel inside the frame whose four neighbours
// all return (most pixels of a target), read straight from the rows; false otherwise.
bool interior_normal(const PixelRays& rays, const Image32f1& depth_m, int x, int y, Eigen::Vector3f& p,
                     Eigen::Vector3f& normal) {
  if (x < 1 || y < 1 || x + 1 >= depth_m.width_px() || y + 1 >= depth_m.height_px()) return false;
  const float* row = depth_m.row(y);
  const float left = row[x - 1], right = row[x + 1], up = depth_m.row(y - 1)[x], down = depth_m.row(y + 1)[x];
  if (!(left > 0 && right > 0 && up > 0 && down > 0)) return false;
  const float a = rays.ray_x[x], b = rays.ray_y[y], z = row[x];
  p = {z * a, z * b, z};
  const Eigen::Vector3f t_u(right * rays.ray_x[x + 1] - left * rays.ray_x[x - 1], b * (right - left), right - left);
  const Eigen::Vector3f t_v(a * (down - up), down * rays.ray_y[y + 1] - up * rays.ray_y[y - 1], down - up);
  normal = t_u.cross(t_v);
  return true;
}

// True unless the surface meets the ray (p itself: the camera sits at C's origin) at more
// than the limit from its normal: cos^2 compared, no square root or arc cosine per pixel.
bool faces_enough(const PixelRays& rays, const Image32f1& depth_m, int x, int y, float cos_limit_sq) {
  Eigen::Vector3f p, normal;
  if (!interior_normal(rays, depth_m, x, y, p, normal) && !surface_normal(rays, depth_m, x, y, p, normal))
    return true;  // an isolated pixel: no normal to judge
  const float along = normal.dot(p);
  return along * along >= cos_limit_sq * normal.squaredNorm() * p.squaredNorm();
}

}  // namespace

double incidence_rad(const Intrinsics& intrinsics, const Image32f1& depth_m, int x, int y) {
  const PixelRays rays(intrinsics, depth_m.width_px(), depth_m.height_px());
  Eigen::Vector3f p, normal;
  if (!surface_normal(rays, depth_m, x, y, p, normal)) return -1;
  const double cos_incidence = std::abs(normal.cast<double>().normalized().dot(p.cast<double>().normalized()));
  return std::acos(std::min(1.0, cos_incidence));
}

void apply_depth_model(const DepthSensorSpec& spec, SensorState& state, const Intrinsics& intrinsics,
                       const Image8u3& rgb, const Image32f1& depth_m, Image32f1& out, DepthModelScratch& scratch) {
  const int w = depth_m.width_px(), h = depth_m.height_px();
  out.create(w, h);
  scratch.noise.create(w, h);
  fill_standard_normal(state.rng, scratch.noise);
  const PixelRays rays(intrinsics, w, h);
  const double cos_limit = std::cos(spec.max_incidence_deg * M_PI / 180.0);
  const float cos_limit_sq = static_cast<float>(cos_limit * cos_limit);
  const double sigma0 = spec.noise_floor_m, k = state.depth_k_per_m;
  const int dark_sum = static_cast<int>(std::ceil(3 * spec.min_brightness));  // mean < min <=> sum < 3 min
  // Each row's read-out depends on its own noise and the true depths around it: rows in stripes.
  for_row_stripes(h, [&](int y_begin, int y_end) {
    for (int y = y_begin; y < y_end; ++y) {
      const float* depth_row = depth_m.row(y);
      const std::uint8_t* rgb_row = rgb.row(y);
      const float* noise = scratch.noise.row(y);
      float* out_row = out.row(y);
      for (int x = 0; x < w; ++x) {
        const double z = depth_row[x];
        const int brightness_sum = rgb_row[3 * x] + rgb_row[3 * x + 1] + rgb_row[3 * x + 2];
        const bool returns = z > 0 && z <= spec.max_range_m && brightness_sum >= dark_sum &&
                             faces_enough(rays, depth_m, x, y, cos_limit_sq);
        // No return, or the true depth plus noise (never pushed through zero into "no return").
        out_row[x] = returns ? static_cast<float>(std::max(z + (sigma0 + k * z * z) * noise[x], 1e-6)) : 0.0f;
      }
    }
  });
}

}  // namespace avt
