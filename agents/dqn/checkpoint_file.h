#pragma once
// The container every DQN file uses (model files and training checkpoints alike):
//   "AVTDQN1\n" | u64 header length | JSON header | u32 section count |
//   per section: u32 name length | name | u64 length | bytes | u64 FNV-1a hash of all before.
// The header says what the file holds (network spec, training state); sections carry torch
// archives. Written atomically (temporary name, then rename); any truncation, stray byte or
// foreign file is an InputError naming the file, never a crash.
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

namespace avt {

struct CheckpointFile {
  nlohmann::json header;                        // "kind", "network", and kind-specific fields
  std::map<std::string, std::string> sections;  // name -> bytes ("online", "target", "optimizer")
};

void write_checkpoint_file(const std::filesystem::path& path, const CheckpointFile& file);
CheckpointFile read_checkpoint_file(const std::filesystem::path& path);

// The named section, or an InputError naming the file and the section.
const std::string& checkpoint_section(const CheckpointFile& file, const std::string& name,
                                      const std::filesystem::path& path);

}  // namespace avt
