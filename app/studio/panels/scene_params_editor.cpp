#include "app/studio/panels/scene_params_editor.h"

#include <imgui.h>

#include <cmath>
#include <string>
#include <type_traits>

#include "app/studio/panels/edit_fields.h"
#include "app/studio/widgets/named_widgets.h"
#include "engine/scene/enum_names.h"
#include "engine/scene/scene_fields.h"

namespace avt {

namespace {

// As many decimals as the drag step has: 0.5 -> "%.1f", 0.01 -> "%.2f", 1 -> "%.0f".
std::string format_for(double step) {
  const int decimals = step > 0 && step < 1 ? static_cast<int>(std::ceil(-std::log10(step) - 1e-9)) : 0;
  return "%." + std::to_string(decimals) + "f";
}

// The script name of a field's checkbox: "editor/actuator-noise" for actuator_noise.
std::string widget_name(const char* key) {
  std::string name = std::string("editor/") + key;
  for (char& c : name) c = c == '_' ? '-' : c;
  return name;
}

// A choice as a combo of its enum's names.
template <typename Enum>
bool edit_choice(const char* label, Enum& value) {
  bool changed = false;
  if (!ImGui::BeginCombo(label, name_of(value, enum_names(Enum{})))) return false;
  for (const auto& [name, option] : enum_names(Enum{}))
    if (ImGui::Selectable(name, option == value) && option != value) {
      value = option;
      changed = true;
    }
  ImGui::EndCombo();
  return changed;
}

// One field's widget, labelled with its JSON key; the type of the member picks the widget.
// Ranges are not clamped: the draft's validation (model/scene_edits.h) judges the values.
template <typename S, typename T>
bool edit_value(WidgetRegistry& widgets, const SpecField<S>& f, T& value) {
  if constexpr (std::is_same_v<T, double>) {
    return edit_number(f.key, value, f.step, format_for(f.step).c_str());
  } else if constexpr (std::is_same_v<T, int>) {
    // A small range (blur_level) is a slider; the others drag.
    if (f.step <= 0) return ImGui::SliderInt(f.key, &value, static_cast<int>(f.min), static_cast<int>(f.max));
    return edit_int(f.key, value, static_cast<float>(f.step));
  } else if constexpr (std::is_same_v<T, bool>) {
    return named_checkbox(widgets, widget_name(f.key), f.key, &value);
  } else if constexpr (std::is_same_v<T, Eigen::Vector3d>) {
    return edit_vec3(f.key, value, f.step, format_for(f.step).c_str());
  } else if constexpr (std::is_enum_v<T>) {
    return edit_choice(f.key, value);
  } else {
    return false;  // strings and seeds have editors of their own (editor_panel.cpp)
  }
}

// Every field of S's table, in file order, with its help as the tooltip.
template <typename S>
bool edit_fields(WidgetRegistry& widgets, S& spec) {
  bool changed = false;
  for (const SpecField<S>& f : spec_fields<S>()) {
    std::visit([&](auto member) { changed |= edit_value(widgets, f, spec.*member); }, f.member);
    if (*f.help && ImGui::IsItemHovered()) ImGui::SetTooltip("%s [%s]", f.help, *f.unit ? f.unit : "-");
  }
  return changed;
}

}  // namespace

bool edit_chaser(WidgetRegistry& widgets, ChaserSpec& chaser) { return edit_fields(widgets, chaser); }
bool edit_camera(WidgetRegistry& widgets, CameraSpec& camera) { return edit_fields(widgets, camera); }
bool edit_perturbations(WidgetRegistry& widgets, PerturbationSpec& p) { return edit_fields(widgets, p); }
bool edit_episode(WidgetRegistry& widgets, EpisodeSpec& episode) { return edit_fields(widgets, episode); }

}  // namespace avt
