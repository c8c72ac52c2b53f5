#include "engine/io/target_library.h"

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/io/input_error.h"
#include "engine/io/json_reader.h"

namespace avt {

std::filesystem::path asset_dir() {
  if (const char* env = std::getenv("AVT_ASSET_DIR")) return env;
  return AVT_DEFAULT_ASSET_DIR;
}

TargetLibrary TargetLibrary::load(const std::filesystem::path& manifest) {
  const std::string label = manifest.string();
  const nlohmann::json document = read_json_file(manifest, "target manifest");
  TargetLibrary library;
  JsonReader root(document, label, "$");
  for (const auto& [element, path] : root.array("targets")) {
    JsonReader in(*element, label, path);
    LibraryEntry entry;
    std::string relative;
    in.string("name", entry.name);
    in.string("category", entry.category);
    in.string("split", entry.split);
    in.string("file", relative);
    in.number("size_m", entry.size_m, 0.0, 1e4);
    in.integer("triangles", entry.triangles, 0, 100000000);
    in.reject_unknown_keys();
    entry.file = manifest.parent_path() / relative;
    library.entries_.push_back(entry);
  }
  root.reject_unknown_keys();
  return library;
}

const TargetLibrary& TargetLibrary::shipped() {
  static const TargetLibrary library = load(asset_dir() / "targets" / "manifest.json");
  return library;
}

const LibraryEntry* TargetLibrary::find(const std::string& name) const {
  for (const LibraryEntry& entry : entries_)
    if (entry.name == name) return &entry;
  return nullptr;
}

std::vector<LibraryEntry> TargetLibrary::split(const std::string& which) const {
  std::vector<LibraryEntry> chosen;
  for (const LibraryEntry& entry : entries_)
    if (which == "all" || entry.split == which) chosen.push_back(entry);
  return chosen;
}

std::string TargetLibrary::names() const {
  std::string text;
  for (const LibraryEntry& entry : entries_) text += (text.empty() ? "" : ", ") + entry.name;
  return text;
}

}  // namespace avt
