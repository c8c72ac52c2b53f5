#include "engine/scene/scene_docs.h"

#include <cstdio>
#include <stdexcept>
#include <type_traits>

#include "engine/scene/enum_names.h"
#include "engine/scene/scene_fields.h"

namespace avt {

namespace {

constexpr std::string_view kOpen = "<!-- scene-fields: ";
constexpr std::string_view kOpenEnd = " -->";
constexpr std::string_view kClose = "<!-- /scene-fields -->";

// %g as the error messages print ranges, with a shorter exponent (1e+09 -> 1e9).
std::string short_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  std::string s = text;
  if (const auto e = s.find("e+"); e != std::string::npos) s.erase(e + 1, 1);
  if (const auto e = s.find('e'); e != std::string::npos)
    while (s.size() > e + 2 && s[e + 1 + (s[e + 1] == '-')] == '0') s.erase(e + 1 + (s[e + 1] == '-'), 1);
  return s;
}

std::string range(double min, double max) { return "[" + short_number(min) + ", " + short_number(max) + "]"; }

// A field's default (its struct's initialiser) as it would stand in a scene file.
template <typename T>
std::string default_text(const T& value) {
  if constexpr (std::is_same_v<T, double>) return "`" + short_number(value) + "`";
  else if constexpr (std::is_same_v<T, bool>) return value ? "`true`" : "`false`";
  else if constexpr (std::is_same_v<T, std::string>) return "`\"" + value + "\"`";
  else if constexpr (std::is_same_v<T, Eigen::Vector3d>)
    return "`[" + short_number(value.x()) + ", " + short_number(value.y()) + ", " + short_number(value.z()) + "]`";
  else if constexpr (std::is_enum_v<T>) return "`\"" + std::string(name_of(value, enum_names(T{}))) + "\"`";
  else return "`" + std::to_string(value) + "`";
}

// The values a field accepts, in the reader's terms.
template <typename S, typename T>
std::string allowed_text(const SpecField<S>& f) {
  if constexpr (std::is_same_v<T, double> || std::is_same_v<T, int>) return range(f.min, f.max);
  else if constexpr (std::is_same_v<T, Eigen::Vector3d>) return "each in " + range(f.min, f.max);
  else if constexpr (std::is_same_v<T, std::uint64_t>) return "[0, 2^64 - 1]";
  else if constexpr (std::is_enum_v<T>) {
    std::string names;
    for (const auto& [name, option] : enum_names(T{})) names += (names.empty() ? "`" : ", `") + std::string(name) + "`";
    return names;
  } else return "";
}

// A table cell: pipes escaped so they stay inside it.
std::string cell(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

template <typename S>
std::string table(const std::string& prefix) {
  std::string text = "| JSON path | type | unit | default | allowed | meaning |\n|---|---|---|---|---|---|\n";
  const S defaults{};
  for (const SpecField<S>& f : spec_fields<S>())
    std::visit(
        [&](auto member) {
          using T = std::decay_t<decltype(defaults.*member)>;
          text += "| `" + prefix + "." + f.key + "` | " + field_type(f) + " | " + (*f.unit ? f.unit : "–") + " | " +
                  default_text(defaults.*member) + " | " + cell(allowed_text<S, T>(f)) + " | " + cell(f.help) + " |\n";
        },
        f.member);
  return text;
}

std::string section_table(const std::string& section) {
  if (section == "top") return table<SceneSpec>("$");
  if (section == "chaser") return table<ChaserSpec>("$.chaser");
  if (section == "camera") return table<CameraSpec>("$.camera");
  if (section == "targets") return table<TargetSpec>("$.targets[i]");
  if (section == "initial") return table<InitialStateSpec>("$.targets[i].initial");
  if (section == "perturbations") return table<PerturbationSpec>("$.perturbations");
  if (section == "sensors.camera") return table<CameraSensorSpec>("$.sensors.camera");
  if (section == "sensors.depth") return table<DepthSensorSpec>("$.sensors.depth");
  if (section == "sensors.randomise") return table<SensorRandomiseSpec>("$.sensors.randomise");
  if (section == "episode") return table<EpisodeSpec>("$.episode");
  if (section == "mesh_import") return table<MeshImportLimits>("$.mesh_import");
  if (section == "lighting") return table<LightingSpec>("$.lighting");
  if (section == "earth") return table<EarthSpec>("$.lighting.earth");
  if (section == "eclipse") return table<EclipseSpec>("$.lighting.eclipse");
  if (section == "randomisation_lighting") return table<LightingRandomisationSpec>("$.randomisation.lighting");
  if (section == "orbit") return table<OrbitSpec>("$.orbit");
  throw std::runtime_error("unknown scene-fields section \"" + section + "\"");
}

}  // namespace

std::string with_scene_field_tables(const std::string& markdown) {
  std::string out;
  std::size_t at = 0;
  // Copy up to each opening marker, then the marker, the fresh table and the closing marker.
  for (std::size_t open; (open = markdown.find(kOpen, at)) != std::string::npos;) {
    const std::size_t name_end = markdown.find(kOpenEnd, open + kOpen.size());
    const std::size_t close = markdown.find(kClose, open);
    if (name_end == std::string::npos || close == std::string::npos)
      throw std::runtime_error("unclosed scene-fields block");
    const std::string section = markdown.substr(open + kOpen.size(), name_end - open - kOpen.size());
    out += markdown.substr(at, open - at);
    out += std::string(kOpen) + section + std::string(kOpenEnd) + "\n" + section_table(section);
    out += kClose;
    at = close + kClose.size();
  }
  return out + markdown.substr(at);
}

}  // namespace avt
