#pragma once
// N environments on one CompiledWorld (meshes uploaded once), stepped together with
// Gymnasium 1.x's next-step autoreset: after a step in which environment i terminated or was
// truncated, the next step() resets i instead of stepping it (its command is ignored) and
// reports the first observation of the new episode with reward 0, neither terminated nor
// truncated. Environment i's episodes follow from the reset seed alone (vector_env_seed and
// stream_seed of engine/env/episode_seeds.h: its first is seed + i, as Gymnasium seeds a
// vector of environments), so a run is the same whatever the caller's thread count, and whatever OpenCV's (cv::setNumThreads): the physics and the
// work after each read-back run on OpenCV's thread pool, one environment per task, and only
// the drawing stays on the calling thread, in the compiled world's one GL context.
//
// The batch renderer (batch_render = true) draws the N cameras of one step into tiles of one
// framebuffer in the compiled world's GL context and reads it back once; each environment
// then finishes its step from its tile. Physics, rewards and masks are the same as with one
// render per environment, but a tile's window offset changes llvmpipe's interpolation
// rounding: colours may differ by one level. It is off by default: on these 2 cores it
// measured no faster (README, "Vector environments"), and per-environment rendering gives
// exactly what N single environments give.
#include <cstdint>
#include <memory>
#include <vector>

#include "engine/env/compiled_world.h"
#include "engine/env/episode_state.h"
#include "engine/env/observation.h"
#include "engine/env/step_scratch.h"

namespace avt {

class VectorEnv {
 public:
  // Throws InputError on a bad scene and when num_envs < 1.
  VectorEnv(const SceneSpec& scene, int num_envs, bool batch_render = false);
  ~VectorEnv();

  int size() const { return static_cast<int>(slots_.size()); }
  // Environment i starts from episode_seed(seed, i, 0) = seed + i.
  void reset(std::uint64_t seed);
  // One command per environment; a wrong count is an InputError.
  void step(const std::vector<ChaserCommand>& commands);

  const StepResult& result(int i) const { return slots_.at(static_cast<std::size_t>(i))->scratch.result; }
  const EpisodeState& state(int i) const { return slots_.at(static_cast<std::size_t>(i))->state; }
  const std::shared_ptr<const CompiledWorld>& world() const { return world_; }

  // The seed of episode k of environment i after reset(seed): stream_seed(seed + i, k).
  static std::uint64_t episode_seed(std::uint64_t seed, int env, std::uint64_t episode);

 private:
  struct Batch;  // the tiled framebuffer and its read-back images
  // Resets environment i (was_reset[i], with seeds[i]) or steps it with (*commands)[i], then
  // renders and finishes every one.
  void advance(const std::vector<bool>& was_reset, const std::vector<std::uint64_t>& seeds,
               const std::vector<ChaserCommand>* commands);
  // Renders every environment's camera in one pass and finishes its step or reset.
  void render_batch(const std::vector<bool>& was_reset);

  std::shared_ptr<const CompiledWorld> world_;
  // One environment: its state and the scratch its steps run in.
  struct Slot {
    EpisodeState state;
    StepScratch scratch;
    explicit Slot(const CompiledWorld& world) : scratch(world) {}
  };
  std::unique_ptr<Batch> batch_;         // null when rendering per environment
  std::vector<std::unique_ptr<Slot>> slots_;  // pinned: Bullet and GL objects do not move
  std::vector<std::uint64_t> episodes_;  // episodes started per environment
  std::vector<bool> ended_;              // ended in the last step: reset at the next one
  std::vector<bool> was_reset_;          // this step resets environment i (step's scratch)
  std::vector<std::uint64_t> seeds_;     // its episode seed when it does (step's scratch)
  std::uint64_t seed_ = 0;
};

}  // namespace avt
