#pragma once
// Studio widgets driven by the scene's field tables (engine/scene/scene_fields.h): each field
// is labelled with its JSON key, dragged by its table step and explained by its help.
#include <imgui.h>

#include <cmath>
#include <string>
#include <type_traits>

#include "app/studio/panels/edit_fields.h"
#include "app/studio/widgets/named_widgets.h"
#include "engine/scene/enum_names.h"
#include "engine/scene/scene_fields.h"

namespace avt {

namespace field_widgets {

// As many decimals as the drag step has: 0.5 -> "%.1f", 0.01 -> "%.2f", 1 -> "%.0f".
inline std::string format_for(double step) {
  const int decimals = step > 0 && step < 1 ? static_cast<int>(std::ceil(-std::log10(step) - 1e-9)) : 0;
  return "%." + std::to_string(decimals) + "f";
}

// The script name of a field's checkbox: "editor/actuator-noise" for actuator_noise.
inline std::string widget_name(const char* key) {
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

}  // namespace field_widgets

// The widget of one field, e.g. edit_field(widgets, initial, &InitialStateSpec::depth_min_m).
template <typename S, typename T>
bool edit_field(WidgetRegistry& widgets, S& spec, T S::*member) {
  const SpecField<S>& f = spec_field(member);
  const bool changed = field_widgets::edit_value(widgets, f, spec.*member);
  if (*f.help && ImGui::IsItemHovered()) ImGui::SetTooltip("%s [%s]", f.help, *f.unit ? f.unit : "-");
  return changed;
}

// Every field of S's table, in file order.
template <typename S>
bool edit_fields(WidgetRegistry& widgets, S& spec) {
  bool changed = false;
  for (const SpecField<S>& f : spec_fields<S>())
    std::visit([&](auto member) { changed |= edit_field(widgets, spec, member); }, f.member);
  return changed;
}

}  // namespace avt
