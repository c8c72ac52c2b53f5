#pragma once
// Every episode seed the project derives, in one place: evaluation protocols, training, the
// studio's next episode, avt.Env's reset() without a seed and the vector environment. The
// protocol formulas keep the values every committed table was made with.
#include <cstddef>
#include <cstdint>

namespace avt {

// Offsets that keep the protocol streams apart: training never replays an evaluation episode.
inline constexpr std::uint64_t kEvaluationSeedOffset = 0;
inline constexpr std::uint64_t kTrainingSeedOffset = 100000;
inline constexpr std::uint64_t kWarmupSeedOffset = 600000;

// base * 1000003 + offset + index: the protocols' seeds (avt eval, avt train).
std::uint64_t protocol_seed(std::uint64_t base, std::uint64_t offset, std::uint64_t index);
// avt eval's episode of one target and repeat: protocol_seed(base, 0, target * 1000 + repeat).
std::uint64_t evaluation_seed(std::uint64_t base, std::size_t target_index, int repeat);

// Episode k of a run reset with `first_seed`: k = 0 is first_seed itself, later episodes are
// splitmix64 mixes of the two, so runs from neighbouring seeds do not share episodes.
std::uint64_t stream_seed(std::uint64_t first_seed, std::uint64_t k);
// The sensor stream of the episode reset with `episode_seed`: stream_seed's mix with a
// constant no run reaches as an episode index, so the camera and depth noise draw nothing
// from the episode's own generator (actuator noise, delay) and vice versa.
inline constexpr std::uint64_t kSensorStreamIndex = 0x53454e534f52ULL;  // "SENSOR"
inline std::uint64_t sensor_seed(std::uint64_t episode_seed) { return stream_seed(episode_seed, kSensorStreamIndex); }
// Streams of randomisation drawn apart from the episode's generator, so that switching one on
// changes no other draw (the sensors' ranges take another stream).
inline constexpr std::uint64_t kLightingRandomisationStream = 0x6c69676874ull;  // "light"
// The seed of one randomisation stream of an episode: a splitmix64 mix of the two.
inline std::uint64_t randomisation_seed(std::uint64_t episode_seed, std::uint64_t stream) {
  return stream_seed(episode_seed, stream);
}
// Environment i of a vector reset with `seed` starts from seed + i, as Gymnasium's vector
// environments seed theirs, so avt.VectorEnv equals a SyncVectorEnv of avt.make.
inline std::uint64_t vector_env_seed(std::uint64_t seed, int env) { return seed + static_cast<std::uint64_t>(env); }

}  // namespace avt
