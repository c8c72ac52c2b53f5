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
      {"backward", MotionPreset::Backward}, {"drift", MotionPreset::Drift}, {"tumble", MotionPreset::Tumble},
      {"ellipse", MotionPreset::Ellipse},   {"along_track", MotionPreset::AlongTrack},
      {"radial_hop", MotionPreset::RadialHop}, {"v_bar_station", MotionPreset::VBarStation},
      {"r_bar_station", MotionPreset::RBarStation}, {"random_orbit", MotionPreset::RandomOrbit}};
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

const NameTable<OrbitModel>& orbit_model_names() {
  static const NameTable<OrbitModel> names = {
      {"free", OrbitModel::Free}, {"hcw", OrbitModel::Hcw}, {"two_body", OrbitModel::TwoBody}};
  return names;
}

const NameTable<Boresight>& boresight_names() {
  static const NameTable<Boresight> names = {{"v_bar", Boresight::VBar}, {"r_bar", Boresight::RBar}};
  return names;
}

const NameTable<EclipseModel>& eclipse_model_names() {
  static const NameTable<EclipseModel> names = {
      {"schedule", EclipseModel::Schedule}, {"cylindrical", EclipseModel::Cylindrical}, {"conical", EclipseModel::Conical}};
  return names;
}

const NameTable<AttitudeMode>& attitude_names() {
  static const NameTable<AttitudeMode> names = {{"fixed", AttitudeMode::Fixed}, {"controlled", AttitudeMode::Controlled}};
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
const char* to_string(OrbitModel model) { return name_of(model, orbit_model_names()); }
const char* to_string(Boresight boresight) { return name_of(boresight, boresight_names()); }
const char* to_string(EclipseModel model) { return name_of(model, eclipse_model_names()); }
const char* to_string(AttitudeMode mode) { return name_of(mode, attitude_names()); }

}  // namespace avt
