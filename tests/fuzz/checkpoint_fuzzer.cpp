// The DQN file reader (read_checkpoint_file, agents/dqn/checkpoint_file.h) and the network spec
// in its header, on arbitrary bytes: a file or an InputError. The harness appends the FNV-1a
// checksum the format ends with, so that mutations reach the parser behind it rather than
// stopping at the checksum. The torch archives inside are LibTorch's to parse, not fuzzed here.
#include <cstddef>
#include <cstdint>
#include <string>

#include "agents/dqn/checkpoint_file.h"
#include "agents/dqn/network_spec.h"
#include "engine/io/input_error.h"
#include "tests/fuzz/fuzz_input_file.h"

namespace {
// The format's checksum (agents/dqn/checkpoint_file.cpp): FNV-1a over every byte before it.
std::string with_checksum(const std::uint8_t* data, std::size_t size) {
  std::uint64_t hash = 1469598103934665603ULL;
  for (std::size_t i = 0; i < size; ++i) hash = (hash ^ data[i]) * 1099511628211ULL;
  std::string bytes(reinterpret_cast<const char*>(data), size);
  bytes.append(reinterpret_cast<const char*>(&hash), sizeof hash);
  return bytes;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes = with_checksum(data, size);
  const std::filesystem::path file =
      avt::fuzz::write_input(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), "model.avtdqn");
  try {
    const avt::CheckpointFile checkpoint = avt::read_checkpoint_file(file);
    if (checkpoint.header.contains("network"))
      avt::network_spec_from_json(checkpoint.header["network"], file.string());
  } catch (const avt::InputError&) {
  }
  return 0;
}
