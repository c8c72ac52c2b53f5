#pragma once
// What the DQN file tests share: a scratch folder per test file, and random states to feed
// networks (any bytes are a valid state).
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "agents/dqn/network_spec.h"

namespace avt::testing {

// temp/FOLDER/NAME, the folder created; FOLDER keeps test files that run in parallel apart.
inline std::filesystem::path scratch_file(const std::string& folder, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / folder;
  std::filesystem::create_directories(dir);
  return dir / name;
}

// n states of spec.state_bytes() random bytes each, the same for the same seed.
inline std::vector<std::uint8_t> random_states(const NetworkSpec& spec, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::uint8_t> states(static_cast<std::size_t>(n) * spec.state_bytes());
  for (auto& byte : states) byte = static_cast<std::uint8_t>(rng());
  return states;
}

}  // namespace avt::testing
