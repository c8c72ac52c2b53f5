#include "engine/io/json_reader.h"

#include <cmath>
#include <cstdio>
#include <fstream>

#include "engine/io/input_error.h"

namespace avt {

std::string range_text(double min, double max) {
  char text[64];
  std::snprintf(text, sizeof text, "[%g, %g]", min, max);
  return text;
}

nlohmann::json read_json_file(const std::filesystem::path& path, const std::string& what) {
  const std::string label = path.string();
  if (std::filesystem::is_directory(path)) throw InputError(label, "", "is a folder, expected a " + what);
  std::ifstream file(path);
  if (!file) throw InputError(label, "", "cannot open " + what);
  // Every parser exception is the file's fault: a syntax error (parse_error), and also a
  // number too large for a double (out_of_range 406, found by tests/fuzz/scene_json_fuzzer).
  try {
    return nlohmann::json::parse(file);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(label, "", std::string("malformed JSON: ") + e.what());
  }
}

JsonReader::JsonReader(const nlohmann::json& object, std::string file, std::string path)
    : object_(object), file_(std::move(file)), path_(std::move(path)) {
  if (!object_.is_object()) throw InputError(file_, path_, "must be a JSON object");
}

void JsonReader::fail(const std::string& key, const std::string& message) const {
  throw InputError(file_, path_of(key), message);
}

const nlohmann::json* JsonReader::find(const char* key) {
  known_keys_.insert(key);
  auto it = object_.find(key);
  return it == object_.end() ? nullptr : &*it;
}

void JsonReader::number(const char* key, double& value, double min, double max) {
  const nlohmann::json* field = find(key);
  if (!field) return;
  if (!field->is_number()) fail(key, "must be a number in " + range_text(min, max));
  const double v = field->get<double>();
  if (!std::isfinite(v) || v < min || v > max)
    fail(key, "out of range: " + field->dump() + " not in " + range_text(min, max));
  value = v;
}

void JsonReader::integer(const char* key, int& value, int min, int max) {
  const nlohmann::json* field = find(key);
  if (!field) return;
  if (!field->is_number_integer())
    fail(key, "must be an integer in " + range_text(min, max));
  const long long v = field->get<long long>();
  if (v < min || v > max)
    fail(key, "out of range: " + field->dump() + " not in " + range_text(min, max));
  value = static_cast<int>(v);
}

void JsonReader::unsigned_integer(const char* key, std::uint64_t& value) {
  const nlohmann::json* field = find(key);
  if (!field) return;
  if (!field->is_number_integer() || (!field->is_number_unsigned() && field->get<long long>() < 0))
    fail(key, "must be a non-negative integer");
  value = field->get<std::uint64_t>();
}

void JsonReader::boolean(const char* key, bool& value) {
  const nlohmann::json* field = find(key);
  if (!field) return;
  if (!field->is_boolean()) fail(key, "must be true or false");
  value = field->get<bool>();
}

void JsonReader::string(const char* key, std::string& value) {
  const nlohmann::json* field = find(key);
  if (!field) return;
  if (!field->is_string()) fail(key, "must be a string");
  value = field->get<std::string>();
}

void JsonReader::vec3(const char* key, Eigen::Vector3d& value, double min, double max) {
  const nlohmann::json* field = find(key);
  if (!field) return;
  if (!field->is_array() || field->size() != 3)
    fail(key, "must be an array of 3 numbers, each in " + range_text(min, max));
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    const auto& element = (*field)[i];
    const std::string element_key = std::string(key) + "[" + std::to_string(i) + "]";
    if (!element.is_number()) fail(element_key, "must be a number in " + range_text(min, max));
    v[i] = element.get<double>();
    if (!std::isfinite(v[i]) || v[i] < min || v[i] > max)
      fail(element_key, "out of range: " + element.dump() + " not in " + range_text(min, max));
  }
  value = v;
}

std::optional<JsonReader> JsonReader::object(const char* key) {
  const nlohmann::json* field = find(key);
  if (!field) return std::nullopt;
  return JsonReader(*field, file_, path_of(key));
}

std::vector<std::pair<const nlohmann::json*, std::string>> JsonReader::array(const char* key) {
  std::vector<std::pair<const nlohmann::json*, std::string>> elements;
  const nlohmann::json* field = find(key);
  if (!field) return elements;
  if (!field->is_array()) fail(key, "must be an array");
  for (std::size_t i = 0; i < field->size(); ++i)
    elements.emplace_back(&(*field)[i], path_of(key) + "[" + std::to_string(i) + "]");
  return elements;
}

void JsonReader::reject_unknown_keys() const {
  for (const auto& [key, unused] : object_.items()) {
    if (known_keys_.count(key)) continue;
    std::string allowed;
    for (const auto& k : known_keys_) allowed += (allowed.empty() ? "" : ", ") + k;
    throw InputError(file_, path_of(key), "unknown key (allowed: " + allowed + ")");
  }
}

}  // namespace avt
