#include "app/studio/panels/sky_overlay.h"

#include <cmath>

namespace avt {

namespace {
const ImU32 kRadialColour = IM_COL32(235, 70, 70, 255);
const ImU32 kAlongTrackColour = IM_COL32(70, 215, 90, 255);
const ImU32 kNormalColour = IM_COL32(80, 130, 255, 255);
const ImU32 kFlightColour = IM_COL32(120, 255, 150, 230);
const ImU32 kEarthColour = IM_COL32(90, 170, 255, 230);
const ImU32 kSunColour = IM_COL32(255, 220, 60, 240);
constexpr double kSameDirectionCos = 0.9998;  // cos 1 deg: the lighting's Earth is the orbit's nadir
constexpr float kArrowHeadPx = 10;            // px, the arrowhead's sides
}  // namespace

Eigen::Matrix3d lvlh_axes_I(const Eigen::Matrix3d& R_L_I) { return R_L_I.transpose(); }

SkyOverlay sky_overlay(const SkyView& sky, const Eigen::Vector3d& p_I_target_m, const Eigen::Vector3d& p_I_chaser_m,
                       const Eigen::Vector3d& sun_direction_I) {
  SkyOverlay o;
  const Eigen::Matrix3d axes_I = lvlh_axes_I(sky.R_L_I);
  const Eigen::Vector3d x_L = axes_I.col(0), y_L = axes_I.col(1), z_L = axes_I.col(2);
  const auto from_target = [&](const Eigen::Vector3d& axis, ImU32 colour, const char* label) {
    return OverlayLine{p_I_target_m, p_I_target_m + kLvlhAxisLengthM * axis, colour, label, true};
  };
  o.orbit.push_back(from_target(x_L, kRadialColour, "x_L radial"));
  o.orbit.push_back(from_target(y_L, kAlongTrackColour, "y_L along-track"));
  o.orbit.push_back(from_target(z_L, kNormalColour, "z_L normal"));
  // The reference point is I's origin (where the chaser started).
  const Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  o.orbit.push_back({origin, origin + kSkyLineLengthM * y_L, kFlightColour, "flight", true});
  o.orbit.push_back({p_I_chaser_m, p_I_chaser_m - kSkyLineLengthM * x_L, kEarthColour, "nadir: Earth", true});
  // The Earth of the lighting block, when it is not where the orbit puts it.
  if (sky.earth_visible && sky.earth_nadir_I.dot(-x_L) < kSameDirectionCos)
    o.orbit.push_back({p_I_chaser_m, p_I_chaser_m + kSkyLineLengthM * sky.earth_nadir_I, kEarthColour,
                       "Earth (lighting)", true});
  o.sun = {p_I_target_m, p_I_target_m - kSkyLineLengthM * sun_direction_I.normalized(), kSunColour, "sun", false};
  return o;
}

void draw_overlay_line(ImDrawList& list, const ViewProjector& view, const OverlayLine& line) {
  view.line(list, line.from_I_m, line.to_I_m, line.colour, 2.0f);
  const auto a = view.point(line.from_I_m), b = view.point(line.to_I_m);
  if (!a || !b) return;
  const float dx = b->x - a->x, dy = b->y - a->y, length = std::sqrt(dx * dx + dy * dy);
  if (length < 1) return;
  const float ux = dx / length, uy = dy / length;
  // The arrowhead: two sides 25 deg off the shaft, back from the tip.
  if (line.arrow) {
    const float c = std::cos(0.44f), s = std::sin(0.44f);
    const ImVec2 left(b->x - kArrowHeadPx * (c * ux - s * uy), b->y - kArrowHeadPx * (s * ux + c * uy));
    const ImVec2 right(b->x - kArrowHeadPx * (c * ux + s * uy), b->y - kArrowHeadPx * (-s * ux + c * uy));
    list.AddTriangleFilled(*b, left, right, line.colour);
  }
  if (*line.label) list.AddText(ImVec2(b->x + 6 * ux + 2, b->y + 6 * uy - 7), line.colour, line.label);
}

void draw_sun_marker(ImDrawList& list, ImVec2 centre, bool held) {
  constexpr float kRadiusPx = 7, kRayPx = 12;
  const ImU32 colour = held ? IM_COL32(255, 255, 160, 255) : kSunColour;
  list.AddCircleFilled(centre, kRadiusPx, colour, 20);
  for (int k = 0; k < 8; ++k) {
    const float angle = static_cast<float>(k) * 0.785398f;
    const float cx = std::cos(angle), sy = std::sin(angle);
    list.AddLine(ImVec2(centre.x + (kRadiusPx + 2) * cx, centre.y + (kRadiusPx + 2) * sy),
                 ImVec2(centre.x + kRayPx * cx, centre.y + kRayPx * sy), colour, 1.5f);
  }
}

}  // namespace avt
