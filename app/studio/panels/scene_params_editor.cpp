#include "app/studio/panels/scene_params_editor.h"

#include <imgui.h>

#include "app/studio/panels/edit_fields.h"
#include "app/studio/widgets/named_widgets.h"

namespace avt {

bool edit_chaser(ChaserSpec& c) {
  bool changed = false;
  int mode = static_cast<int>(c.actuator);
  if (ImGui::Combo("actuator", &mode, "force\0velocity\0position\0")) {
    c.actuator = static_cast<ActuatorMode>(mode);
    changed = true;
  }
  changed |= edit_number("mass kg", c.mass_kg, 0.5, "%.1f");
  changed |= edit_number("max force N", c.max_force_n, 0.5, "%.1f");
  changed |= edit_number("max speed m/s", c.max_speed_mps, 0.05, "%.2f");
  changed |= edit_number("position step m", c.position_step_m, 0.01, "%.2f");
  changed |= edit_vec3("size m", c.size_m, 0.01);
  return changed;
}

bool edit_camera(CameraSpec& k) {
  bool changed = edit_int("width px", k.width_px);
  changed |= edit_int("height px", k.height_px);
  changed |= edit_number("fov x deg", k.fov_x_deg, 0.2, "%.1f");
  changed |= edit_number("fov y deg", k.fov_y_deg, 0.2, "%.1f");
  changed |= edit_number("near m", k.near_m, 0.01);
  changed |= edit_number("far m", k.far_m, 0.1, "%.1f");
  return changed;
}

bool edit_perturbations(WidgetRegistry& widgets, PerturbationSpec& p) {
  bool changed = named_checkbox(widgets, "editor/actuator-noise", "actuator noise", &p.actuator_noise);
  ImGui::SameLine();
  changed |= edit_number("std##noise", p.noise_std, 0.01, "%.2f");
  changed |= named_checkbox(widgets, "editor/time-delay", "time delay", &p.time_delay);
  ImGui::SameLine();
  changed |= edit_number("max s##delay", p.max_delay_s, 0.01, "%.2f");
  changed |= ImGui::SliderInt("blur level", &p.blur_level, 0, 4);
  return changed;
}

bool edit_episode(EpisodeSpec& e) {
  bool changed = edit_vec3("r* m", e.r_star_m, 0.05);
  changed |= edit_number("lambda 1/m", e.lambda, 0.01, "%.2f");
  changed |= edit_number("in-view reward", e.in_view_reward, 0.1, "%.1f");
  changed |= edit_number("out-of-view reward", e.out_of_view_reward, 0.1, "%.1f");
  changed |= edit_number("lost distance m", e.lost_distance_m, 0.1, "%.1f");
  changed |= edit_int("patience W steps", e.patience_steps, 0.1f);
  changed |= edit_int("max steps", e.max_steps, 5.0f);
  changed |= edit_number("control period s", e.control_period_s, 0.001);
  changed |= edit_int("substeps", e.substeps, 0.2f);
  return changed;
}

}  // namespace avt
