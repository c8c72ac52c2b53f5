#include "engine/scene/enum_names.h"

#include "engine/io/input_error.h"

namespace avt {

const NameTable<ActuatorMode>& actuator_names() {
  static const NameTable<ActuatorMode> names = {
      {"force", ActuatorMode::Force}, {"velocity", ActuatorMode::Velocity}, {"position", ActuatorMode::Position}};
  return names;
}

const NameTable<MotionPreset>& motion_names() {
  static const NameTable<MotionPreset> names = {
      {"none", MotionPreset::None},         {"left", MotionPreset::Left},   {"right", MotionPreset::Right},
      {"up", MotionPreset::Up},             {"down", MotionPreset::Down},   {"forward", MotionPreset::Forward},
      {"backward", MotionPreset::Backward}, {"drift", MotionPreset::Drift}, {"tumble", MotionPreset::Tumble}};
  return names;
}

const NameTable<ActionSpace>& action_space_names() {
  static const NameTable<ActionSpace> names = {{"discrete", ActionSpace::Discrete},
                                               {"continuous", ActionSpace::Continuous}};
  return names;
}

const NameTable<ExposureMode>& exposure_names() {
  static const NameTable<ExposureMode> names = {{"fixed", ExposureMode::Fixed}, {"auto", ExposureMode::Auto}};
  return names;
}

std::string name_list(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i)
    text += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return text;
}

void throw_unknown_name(const std::string& name, const std::vector<std::string>& names, const std::string& file,
                        const std::string& field) {
  throw InputError(file, field, "must be " + name_list(names) + " (got \"" + name + "\")");
}

ActuatorMode parse_actuator(const std::string& name, const std::string& file, const std::string& field) {
  return value_named(name, actuator_names(), file, field);
}

const char* to_string(ActuatorMode mode) { return name_of(mode, actuator_names()); }
const char* to_string(MotionPreset preset) { return name_of(preset, motion_names()); }
const char* to_string(ActionSpace space) { return name_of(space, action_space_names()); }

}  // namespace avt
