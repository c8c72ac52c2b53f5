#pragma once
// Validating reader for one JSON object: every field is optional with the caller's default,
// range-checked, and any key left unread is reported as unknown. Errors name the file,
// the JSON path and the allowed range (InputError -> exit code 2).
#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace avt {

// "[min, max]" as every range message prints it (%g).
std::string range_text(double min, double max);

// Parses a JSON file; a missing file, a folder or malformed JSON throws InputError naming it.
nlohmann::json read_json_file(const std::filesystem::path& path, const std::string& what);

class JsonReader {
 public:
  JsonReader(const nlohmann::json& object, std::string file, std::string path);

  void number(const char* key, double& value, double min, double max);
  void integer(const char* key, int& value, int min, int max);
  void unsigned_integer(const char* key, std::uint64_t& value);
  void boolean(const char* key, bool& value);
  void string(const char* key, std::string& value);
  void vec3(const char* key, Eigen::Vector3d& value, double min, double max);

  // A string field restricted to the names in `choices`.
  template <typename Enum>
  void choice(const char* key, Enum& value, const std::vector<std::pair<const char*, Enum>>& choices);

  // A nested object, or nullopt when absent.
  std::optional<JsonReader> object(const char* key);
  // A nested array (empty when absent); each element is handed out with its path.
  std::vector<std::pair<const nlohmann::json*, std::string>> array(const char* key);

  bool has(const char* key) const { return object_.contains(key); }
  // Throws on the first key that no accessor asked for.
  void reject_unknown_keys() const;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  const std::string& file() const { return file_; }

 private:
  const nlohmann::json* find(const char* key);
  std::string path_of(const std::string& key) const { return path_ + "." + key; }

  const nlohmann::json& object_;
  std::string file_;
  std::string path_;
  std::set<std::string> known_keys_;
};

template <typename Enum>
void JsonReader::choice(const char* key, Enum& value,
                        const std::vector<std::pair<const char*, Enum>>& choices) {
  const nlohmann::json* field = find(key);
  if (!field) return;
  std::string allowed;
  for (const auto& [name, option] : choices) {
    if (field->is_string() && field->get<std::string>() == name) {
      value = option;
      return;
    }
    allowed += (allowed.empty() ? "" : ", ") + std::string(name);
  }
  fail(key, "must be one of: " + allowed + " (got " + field->dump() + ")");
}

}  // namespace avt
