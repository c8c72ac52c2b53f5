#include "app/studio/panels/target_editor.h"

#include <imgui.h>

#include <cstddef>

#include "app/studio/model/scene_edits.h"
#include "app/studio/panels/spec_field_widgets.h"
#include "app/studio/widgets/named_widgets.h"

namespace avt {

namespace {

// The paper's Fig. 16 patterns, drift and tumble (sized by motion_speed_mps).
constexpr MotionPreset kPresets[] = {MotionPreset::None,    MotionPreset::Left,     MotionPreset::Right,
                                     MotionPreset::Up,      MotionPreset::Down,     MotionPreset::Forward,
                                     MotionPreset::Backward, MotionPreset::Drift,   MotionPreset::Tumble};
// Natural relative motion about the reference orbit (sized by motion_size_m; the Orbit section
// gives the mean motion).
constexpr MotionPreset kOrbitalPresets[] = {MotionPreset::Ellipse,     MotionPreset::AlongTrack,
                                            MotionPreset::RadialHop,   MotionPreset::VBarStation,
                                            MotionPreset::RBarStation, MotionPreset::RandomOrbit};

// Preset buttons, three to a row; the active one is highlighted.
template <std::size_t N>
bool preset_buttons(WidgetRegistry& widgets, TargetSpec& t, const MotionPreset (&presets)[N]) {
  bool changed = false;
  for (std::size_t i = 0; i < N; ++i) {
    const MotionPreset preset = presets[i];
    if (i % 3) ImGui::SameLine();
    const bool active = t.motion == preset;
    if (active) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
    if (named_button(widgets, std::string("editor/motion-") + to_string(preset), to_string(preset), ImVec2(100, 0))) {
      set_motion_preset(t, preset);
      changed = true;
    }
    if (active) ImGui::PopStyleColor();
  }
  return changed;
}

bool edit_motion(WidgetRegistry& widgets, TargetSpec& t) {
  bool changed = preset_buttons(widgets, t, kPresets);
  changed |= edit_field(widgets, t, &TargetSpec::motion_speed_mps);
  ImGui::TextUnformatted("orbital motion (docs/orbit.md)");
  changed |= preset_buttons(widgets, t, kOrbitalPresets);
  changed |= edit_field(widgets, t, &TargetSpec::motion_size_m);
  return changed;
}

bool edit_initial_state(WidgetRegistry& widgets, InitialStateSpec& s) {
  bool changed = named_checkbox(widgets, "editor/random-initial", "random initial state", &s.random);
  if (s.random) {
    changed |= edit_field(widgets, s, &InitialStateSpec::position_std_xy_m);
    changed |= edit_field(widgets, s, &InitialStateSpec::depth_min_m);
    changed |= edit_field(widgets, s, &InitialStateSpec::depth_max_m);
    changed |= edit_field(widgets, s, &InitialStateSpec::velocity_std_mps);
    changed |= edit_field(widgets, s, &InitialStateSpec::max_spin_degps);
  } else {
    changed |= edit_field(widgets, s, &InitialStateSpec::p_C_T_m);
    changed |= edit_field(widgets, s, &InitialStateSpec::attitude_deg);
    changed |= edit_field(widgets, s, &InitialStateSpec::v_C_T_mps);
    changed |= edit_field(widgets, s, &InitialStateSpec::w_T_degps);
  }
  return changed;
}

}  // namespace

bool edit_target(WidgetRegistry& widgets, TargetSpec& t) {
  ImGui::Text("%s: %s", t.model.empty() ? "mesh" : "model", t.model.empty() ? t.mesh_path.c_str() : t.model.c_str());
  ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.6f);
  bool changed = edit_field(widgets, t, &TargetSpec::scale);
  changed |= edit_field(widgets, t, &TargetSpec::mass_kg);
  changed |= named_checkbox(widgets, "editor/tumble", "torque-free tumbling", &t.tumble);
  ImGui::TextUnformatted("motion preset");
  changed |= edit_motion(widgets, t);
  changed |= edit_initial_state(widgets, t.initial);
  ImGui::PopItemWidth();
  return changed;
}

}  // namespace avt
