#pragma once
// Each scene enum's names, written once: scene files, command lines, model files and reports
// all read and print them through these tables.
#include <string>
#include <utility>
#include <vector>

#include "engine/scene/scene_spec.h"

namespace avt {

template <typename Enum>
using NameTable = std::vector<std::pair<const char*, Enum>>;

const NameTable<ActuatorMode>& actuator_names();  // force, velocity, position
const NameTable<MotionPreset>& motion_names();    // none, left, ..., tumble
const NameTable<ActionSpace>& action_space_names();  // discrete, continuous
const NameTable<ExposureMode>& exposure_names();     // fixed, auto
const NameTable<OrbitModel>& orbit_model_names();    // free, hcw, two_body
const NameTable<Boresight>& boresight_names();       // v_bar, r_bar
const NameTable<EclipseModel>& eclipse_model_names();  // schedule, cylindrical, conical
const NameTable<AttitudeMode>& attitude_names();     // fixed, controlled

// The table of each scene enum by its type, for code generic over a spec's fields
// (engine/scene/spec_field.h).
inline const NameTable<ActuatorMode>& enum_names(ActuatorMode) { return actuator_names(); }
inline const NameTable<MotionPreset>& enum_names(MotionPreset) { return motion_names(); }
inline const NameTable<ActionSpace>& enum_names(ActionSpace) { return action_space_names(); }
inline const NameTable<ExposureMode>& enum_names(ExposureMode) { return exposure_names(); }
inline const NameTable<OrbitModel>& enum_names(OrbitModel) { return orbit_model_names(); }
inline const NameTable<Boresight>& enum_names(Boresight) { return boresight_names(); }
inline const NameTable<EclipseModel>& enum_names(EclipseModel) { return eclipse_model_names(); }
inline const NameTable<AttitudeMode>& enum_names(AttitudeMode) { return attitude_names(); }

// The names alone, in table order (for a command line's choice check and for messages).
template <typename Enum>
std::vector<std::string> names_of(const NameTable<Enum>& table) {
  std::vector<std::string> names;
  for (const auto& entry : table) names.emplace_back(entry.first);
  return names;
}

// "a, b or c": the names for an error message.
std::string name_list(const std::vector<std::string>& names);

// The name of `value` in `table` ("?" when it has none).
template <typename Enum>
const char* name_of(Enum value, const NameTable<Enum>& table) {
  for (const auto& [name, option] : table)
    if (option == value) return name;
  return "?";
}

// Throws InputError(file, field): `name` is not one of `names`.
[[noreturn]] void throw_unknown_name(const std::string& name, const std::vector<std::string>& names,
                                     const std::string& file, const std::string& field);

// The value named `name`; InputError(file, field) listing the names when there is none.
template <typename Enum>
Enum value_named(const std::string& name, const NameTable<Enum>& table, const std::string& file,
                 const std::string& field) {
  for (const auto& [known, option] : table)
    if (name == known) return option;
  throw_unknown_name(name, names_of(table), file, field);
}

// Throws InputError(file, field) naming the accepted names when `name` is not one.
ActuatorMode parse_actuator(const std::string& name, const std::string& file, const std::string& field);

}  // namespace avt
