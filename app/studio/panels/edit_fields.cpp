#include "app/studio/panels/edit_fields.h"

#include <imgui.h>

namespace avt {

bool edit_number(const char* label, double& value, double speed, const char* format) {
  return ImGui::DragScalar(label, ImGuiDataType_Double, &value, static_cast<float>(speed), nullptr, nullptr, format);
}

bool edit_vec3(const char* label, Eigen::Vector3d& value, double speed, const char* format) {
  return ImGui::DragScalarN(label, ImGuiDataType_Double, value.data(), 3, static_cast<float>(speed), nullptr, nullptr,
                            format);
}

bool edit_int(const char* label, int& value, float speed) { return ImGui::DragInt(label, &value, speed); }

bool edit_seed(const char* label, std::uint64_t& value) {
  return ImGui::InputScalar(label, ImGuiDataType_U64, &value);
}

}  // namespace avt
