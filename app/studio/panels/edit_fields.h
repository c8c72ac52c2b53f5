#pragma once
// Editor widgets over SceneSpec fields in scene units (metres, degrees, ...). Each returns true
// when the user changed the value. Ranges are not clamped here: the engine's validation judges
// the edited scene and its message is shown (model/scene_edits.h).
#include <Eigen/Core>
#include <cstdint>

namespace avt {

bool edit_number(const char* label, double& value, double speed, const char* format = "%.3f");
bool edit_vec3(const char* label, Eigen::Vector3d& value, double speed, const char* format = "%.2f");
bool edit_int(const char* label, int& value, float speed = 1.0f);
bool edit_seed(const char* label, std::uint64_t& value);

}  // namespace avt
