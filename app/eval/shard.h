#pragma once
// Sharding (`--shard K/N`): the work units of an evaluation or experiment (one episode, one
// motion study, one training job) are dealt round-robin to N shards, so shards of the same
// run never overlap and together cover every unit. Shard K of N writes only under
// OUT/shards/K-of-N/, and `--merge` folds those folders back into the unsharded layout.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace avt {

struct ShardSpec {
  int index = 1;  // K, 1-based
  int count = 1;  // N

  // Unit number `unit` (0-based, counted within its group) belongs to this shard.
  bool owns(long unit) const { return unit % count == index - 1; }
  std::string label() const;  // "K-of-N", the shard's folder name
};

// "K/N" with 1 <= K <= N. Throws InputError naming --shard otherwise.
ShardSpec parse_shard(const std::string& text);

// OUT/shards/K-of-N.
std::filesystem::path shard_folder(const std::filesystem::path& out, const ShardSpec& shard);

// The shard folders under OUT/shards, by index; InputError (naming the folder) when there are
// none, when they come from runs of different N, or when one of 1..N is missing.
std::vector<std::filesystem::path> complete_shard_set(const std::filesystem::path& out);

// A stable 64-bit FNV-1a digest, as 16 hex digits: fingerprints the inputs a shard ran with.
std::string stable_digest(const std::string& text);
// The file's bytes, for fingerprints ("" when it cannot be read).
std::string file_bytes(const std::filesystem::path& path);

// Marks a unit folder finished: OUT/shards/K-of-N/ROW/shard.json records what ran there.
struct ShardMarker {
  std::string fingerprint;  // digest of the run's inputs (experiment file, scene, options)
  std::string shard;        // "K-of-N"
  long units = 0;           // work units this shard owned in the folder
  double wall_s = 0;        // s, wall time of the folder's work in this shard
};
void write_shard_marker(const std::filesystem::path& folder, const ShardMarker& marker);
// The folder's marker, if it has one.
std::optional<ShardMarker> read_shard_marker(const std::filesystem::path& folder);
// The marker of a folder a merge needs: InputError naming its shard.json when it is missing
// (the shard did not finish) or records other inputs than `fingerprint`.
ShardMarker require_shard_marker(const std::filesystem::path& folder, const std::string& fingerprint);

}  // namespace avt
