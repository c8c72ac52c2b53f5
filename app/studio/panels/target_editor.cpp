#include "app/studio/panels/target_editor.h"

#include <imgui.h>

#include "app/studio/model/scene_edits.h"
#include "app/studio/panels/edit_fields.h"
#include "app/studio/widgets/named_widgets.h"

namespace avt {

namespace {

constexpr MotionPreset kPresets[] = {MotionPreset::None,    MotionPreset::Left,     MotionPreset::Right,
                                     MotionPreset::Up,      MotionPreset::Down,     MotionPreset::Forward,
                                     MotionPreset::Backward, MotionPreset::Drift,   MotionPreset::Tumble};

// Preset buttons, three to a row; the active one is highlighted.
bool edit_motion(WidgetRegistry& widgets, TargetSpec& t) {
  bool changed = false;
  for (int i = 0; i < static_cast<int>(std::size(kPresets)); ++i) {
    const MotionPreset preset = kPresets[i];
    if (i % 3) ImGui::SameLine();
    const bool active = t.motion == preset;
    if (active) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
    if (named_button(widgets, std::string("editor/motion-") + to_string(preset), to_string(preset), ImVec2(90, 0))) {
      set_motion_preset(t, preset);
      changed = true;
    }
    if (active) ImGui::PopStyleColor();
  }
  changed |= edit_number("motion speed m/s", t.motion_speed_mps, 0.01);
  return changed;
}

bool edit_initial_state(WidgetRegistry& widgets, InitialStateSpec& s) {
  bool changed = named_checkbox(widgets, "editor/random-initial", "random initial state", &s.random);
  if (s.random) {
    changed |= edit_number("std x, y m", s.position_std_xy_m, 0.01);
    changed |= edit_number("depth min m", s.depth_min_m, 0.05);
    changed |= edit_number("depth max m", s.depth_max_m, 0.05);
    changed |= edit_number("velocity std m/s", s.velocity_std_mps, 0.01);
    changed |= edit_number("max spin deg/s", s.max_spin_degps, 0.1);
  } else {
    changed |= edit_vec3("p_C_T m", s.p_C_T_m, 0.02);
    changed |= edit_vec3("attitude deg", s.attitude_deg, 0.5, "%.1f");
    changed |= edit_vec3("v_C_T m/s", s.v_C_T_mps, 0.005, "%.3f");
    changed |= edit_vec3("spin w_T deg/s", s.w_T_degps, 0.1, "%.1f");
  }
  return changed;
}

}  // namespace

bool edit_target(WidgetRegistry& widgets, TargetSpec& t) {
  ImGui::Text("%s: %s", t.model.empty() ? "mesh" : "model", t.model.empty() ? t.mesh_path.c_str() : t.model.c_str());
  ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.6f);
  bool changed = edit_number("scale", t.scale, 0.01);
  changed |= edit_number("mass kg", t.mass_kg, 1.0, "%.1f");
  changed |= named_checkbox(widgets, "editor/tumble", "torque-free tumbling", &t.tumble);
  ImGui::TextUnformatted("motion preset");
  changed |= edit_motion(widgets, t);
  changed |= edit_initial_state(widgets, t.initial);
  ImGui::PopItemWidth();
  return changed;
}

}  // namespace avt
