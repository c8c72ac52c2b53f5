#include "app/eval/shard.h"

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "engine/io/atomic_file.h"
#include "engine/io/input_error.h"

namespace avt {

std::string ShardSpec::label() const { return std::to_string(index) + "-of-" + std::to_string(count); }

ShardSpec parse_shard(const std::string& text) {
  static const std::regex pattern(R"(^\s*(\d{1,6})\s*/\s*(\d{1,6})\s*$)");
  std::smatch match;
  if (!std::regex_match(text, match, pattern))
    throw InputError("command line", "--shard", "must be K/N, e.g. 2/3 (got \"" + text + "\")");
  ShardSpec shard{std::stoi(match[1]), std::stoi(match[2])};
  if (shard.count < 1 || shard.index < 1 || shard.index > shard.count)
    throw InputError("command line", "--shard",
                     "K must be between 1 and N (got " + std::to_string(shard.index) + "/" + std::to_string(shard.count) + ")");
  return shard;
}

std::filesystem::path shard_folder(const std::filesystem::path& out, const ShardSpec& shard) {
  return out / "shards" / shard.label();
}

std::vector<std::filesystem::path> complete_shard_set(const std::filesystem::path& out) {
  const std::filesystem::path root = out / "shards";
  static const std::regex name(R"(^(\d+)-of-(\d+)$)");
  std::map<int, std::set<int>> by_count;  // N -> the K found
  if (std::filesystem::is_directory(root))
    for (const auto& entry : std::filesystem::directory_iterator(root)) {
      std::smatch match;
      const std::string folder = entry.path().filename().string();
      if (entry.is_directory() && std::regex_match(folder, match, name))
        by_count[std::stoi(match[2])].insert(std::stoi(match[1]));
    }
  if (by_count.empty())
    throw InputError(root.string(), "", "holds no shard folders (K-of-N): run the shards with --shard K/N first");
  if (by_count.size() > 1) {
    std::string counts;
    for (const auto& [count, found] : by_count) counts += (counts.empty() ? "" : " and ") + std::to_string(count);
    throw InputError(root.string(), "", "mixes shards of runs split " + counts +
                                            " ways; remove the folders of the runs you do not want merged");
  }
  const auto& [count, found] = *by_count.begin();
  std::vector<std::filesystem::path> folders;
  for (int k = 1; k <= count; ++k) {
    const ShardSpec shard{k, count};
    if (!found.count(k))
      throw InputError(shard_folder(out, shard).string(), "", "is missing: shard " + std::to_string(k) + "/" +
                                                                  std::to_string(count) + " never ran here");
    folders.push_back(shard_folder(out, shard));
  }
  return folders;
}

std::string stable_digest(const std::string& text) {
  std::uint64_t hash = 14695981039346656037ULL;  // FNV-1a offset basis
  for (unsigned char c : text) hash = (hash ^ c) * 1099511628211ULL;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

namespace {
constexpr const char* kMarkerFile = "shard.json";
}

void write_shard_marker(const std::filesystem::path& folder, const ShardMarker& m) {
  const nlohmann::json json = {{"fingerprint", m.fingerprint}, {"shard", m.shard}, {"units", m.units},
                               {"wall_s", m.wall_s},           {"finished", true}};
  write_file_atomically(folder / kMarkerFile, json.dump(2) + "\n");
}

std::optional<ShardMarker> read_shard_marker(const std::filesystem::path& folder) {
  const std::filesystem::path path = folder / kMarkerFile;
  if (!std::filesystem::exists(path)) return std::nullopt;
  try {
    const nlohmann::json j = nlohmann::json::parse(std::ifstream(path));
    if (!j.at("finished").get<bool>()) return std::nullopt;
    return ShardMarker{j.at("fingerprint"), j.at("shard"), j.at("units"), j.at("wall_s")};
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

ShardMarker require_shard_marker(const std::filesystem::path& folder, const std::string& fingerprint) {
  const std::optional<ShardMarker> marker = read_shard_marker(folder);
  const std::string path = (folder / kMarkerFile).string();
  if (!marker) throw InputError(path, "finished", "is missing: this shard has not finished this part (see --status)");
  if (marker->fingerprint != fingerprint)
    throw InputError(path, "fingerprint",
                     "records other inputs (" + marker->fingerprint + ") than this merge (" + fingerprint +
                         "): the shards come from a different experiment, experiment file, scene or options");
  return *marker;
}

}  // namespace avt
