#pragma once
// The 18-model target library described by assets/targets/manifest.json.
#include <filesystem>
#include <string>
#include <vector>

namespace avt {

struct LibraryEntry {
  std::string name;              // e.g. "asteroid_05"
  std::string category;          // asteroid, capsule, rocket, satellite, station
  std::string split;             // "train" or "eval" (one-shot protocol, DESIGN.md)
  std::filesystem::path file;    // absolute path of the mesh
  double size_m = 0;             // m, largest bounding-box extent
  int triangles = 0;             // triangle count
};

class TargetLibrary {
 public:
  // Reads a manifest; throws InputError when it is missing or malformed.
  static TargetLibrary load(const std::filesystem::path& manifest);
  // The library shipped in assets/ (or $AVT_ASSET_DIR/targets).
  static const TargetLibrary& shipped();

  const std::vector<LibraryEntry>& entries() const { return entries_; }
  // nullptr when no model has that name.
  const LibraryEntry* find(const std::string& name) const;
  // Models of one split ("train", "eval") or all of them ("all").
  std::vector<LibraryEntry> split(const std::string& which) const;
  // Comma-separated names, for error messages.
  std::string names() const;

 private:
  std::vector<LibraryEntry> entries_;
};

// Root of the shipped assets: $AVT_ASSET_DIR if set, else the source tree's assets/.
std::filesystem::path asset_dir();

}  // namespace avt
