#pragma once
// What the chaser's camera and the observer draw alike: the object ids they write to the
// mask, and the fixed sun of the paper's sky.
#include <Eigen/Core>
#include <cstdint>

namespace avt {

inline constexpr std::uint8_t kTrackedTargetId = 1;  // mask id of target 0; target i has 1 + i
inline constexpr std::uint8_t kChaserId = 200;       // mask id of the chaser (observer only)
// The sun's travel direction in I: from behind the chaser's left shoulder.
inline Eigen::Vector3d sun_direction_I() { return Eigen::Vector3d(0.45, 0.35, 1.0).normalized(); }

}  // namespace avt
