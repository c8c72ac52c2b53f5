#pragma once
// What a merge of shards must reproduce of an unsharded run: every results.csv cell but the
// two speed columns, and every summary.json figure but wall times, speeds and the shard list.
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace avt::testing {

// results.csv lines without decisions_per_s and env_steps_per_s (columns 5 and 6).
inline std::vector<std::string> untimed_rows(const std::filesystem::path& csv) {
  std::vector<std::string> rows;
  std::ifstream in(csv);
  for (std::string line; std::getline(in, line);) {
    std::stringstream cells(line);
    std::string cell, kept;
    for (int column = 0; std::getline(cells, cell, ','); ++column)
      if (column != 5 && column != 6) kept += cell + ",";
    rows.push_back(kept);
  }
  return rows;
}

// The JSON without the figures allowed to differ between a sharded and an unsharded run.
inline nlohmann::json untimed(nlohmann::json json) {
  if (json.is_object()) {
    for (const char* key : {"wall_s", "decisions_per_s", "env_steps_per_s", "shards"}) json.erase(key);
    for (auto& [key, value] : json.items()) value = untimed(value);
  } else if (json.is_array()) {
    for (auto& value : json) value = untimed(value);
  }
  return json;
}

inline nlohmann::json read_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in, nullptr, false);
}

}  // namespace avt::testing
