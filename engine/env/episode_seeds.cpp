#include "engine/env/episode_seeds.h"

namespace avt {

namespace {

// splitmix64 (Steele, Lea and Flood 2014): a good 64-bit mixer for derived seeds.
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

std::uint64_t protocol_seed(std::uint64_t base, std::uint64_t offset, std::uint64_t index) {
  return base * 1000003ULL + offset + index;
}

std::uint64_t evaluation_seed(std::uint64_t base, std::size_t target_index, int repeat) {
  return protocol_seed(base, kEvaluationSeedOffset, target_index * 1000ULL + static_cast<std::uint64_t>(repeat));
}

std::uint64_t stream_seed(std::uint64_t first_seed, std::uint64_t k) {
  return k == 0 ? first_seed : splitmix64(splitmix64(first_seed) ^ k);
}

}  // namespace avt
