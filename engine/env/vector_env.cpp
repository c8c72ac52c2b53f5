#include "engine/env/vector_env.h"

#include <cmath>
#include <exception>
#include <mutex>
#include <opencv2/core/utility.hpp>

#include "engine/env/episode_seeds.h"
#include "engine/env/gpu_scene.h"
#include "engine/env/step.h"
#include "engine/io/input_error.h"

namespace avt {

namespace {

// Runs body(i) for i in [0, n) on OpenCV's thread pool. Each call touches only environment i
// (its Bullet world, state and buffers), so the result is the same whatever the thread count;
// GL stays on the calling thread. The first exception is rethrown here.
template <class Body>
void for_each_env(int n, const Body& body) {
  std::exception_ptr failure;
  std::mutex failure_mutex;
  cv::parallel_for_(cv::Range(0, n), [&](const cv::Range& range) {
    for (int i = range.start; i < range.end; ++i) {
      try {
        body(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  });
  if (failure) std::rethrow_exception(failure);
}

}  // namespace

std::uint64_t VectorEnv::episode_seed(std::uint64_t seed, int env, std::uint64_t episode) {
  return stream_seed(vector_env_seed(seed, env), episode);
}

// One framebuffer of cols x rows camera tiles, read back once per step.
struct VectorEnv::Batch {
  int cols = 1;
  RenderTarget target;
  std::vector<std::vector<DrawItem>> items;
  std::vector<TiledView> views;

  Batch(const CompiledWorld& world, int n)
      : cols(static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))))),
        target(world.gpu().renderer.context(), cols * world.render_intrinsics().width_px,
               ((n + cols - 1) / cols) * world.render_intrinsics().height_px),
        items(static_cast<std::size_t>(n)),
        views(static_cast<std::size_t>(n)) {}

  PixelRect tile_rect(int i, const Intrinsics& k) const {
    return {(i % cols) * k.width_px, (i / cols) * k.height_px, k.width_px, k.height_px};
  }
};

VectorEnv::~VectorEnv() = default;

VectorEnv::VectorEnv(const SceneSpec& scene, int num_envs, bool batch_render) {
  if (num_envs < 1)
    throw InputError("arguments", "num_envs", "must be at least 1 (got " + std::to_string(num_envs) + ")");
  world_ = CompiledWorld::compile(scene);
  slots_.reserve(static_cast<std::size_t>(num_envs));
  for (int i = 0; i < num_envs; ++i) slots_.push_back(std::make_unique<Slot>(*world_));
  episodes_.assign(slots_.size(), 0);
  ended_.assign(slots_.size(), false);
  if (batch_render) batch_ = std::make_unique<Batch>(*world_, num_envs);
}

void VectorEnv::render_batch(const std::vector<bool>& was_reset) {
  Batch& b = *batch_;
  const Intrinsics& k = world_->render_intrinsics();
  for (int i = 0; i < size(); ++i) {
    const PixelRect tile = b.tile_rect(i, k);
    camera_view(*world_, slots_[i]->state, slots_[i]->scratch, b.items[i], b.views[i].lighting);
    b.views[i].items = &b.items[i];
    b.views[i].x_px = tile.x;
    b.views[i].y_px = tile.y;
  }
  world_->gpu().renderer.draw_tiles(b.target, k, b.views);
  b.target.read_pixels();
  for_each_env(size(), [&](int i) {
    finish_frame(*world_, slots_[i]->state, slots_[i]->scratch, b.target, b.tile_rect(i, k), was_reset[i]);
  });
}

// Physics and the work after the read-back run in parallel; the cameras are drawn on this
// thread, in the one GL context.
void VectorEnv::advance(const std::vector<bool>& was_reset, const std::vector<std::uint64_t>& seeds,
                        const std::vector<ChaserCommand>* commands) {
  for_each_env(size(), [&](int i) {
    Slot& s = *slots_[i];
    if (was_reset[i]) reset_physics(*world_, s.state, s.scratch, seeds[i]);
    else step_physics(*world_, s.state, s.scratch, (*commands)[i]);
  });
  if (batch_) {
    render_batch(was_reset);
    return;
  }
  // Every frame is queued before the first read-back waits, so llvmpipe's rasterizer threads
  // work on frame i while this thread draws frame i + 1; the pixels are those of draw_camera.
  for (int i = 0; i < size(); ++i) draw_camera_frame(*world_, slots_[i]->state, slots_[i]->scratch);
  for (int i = 0; i < size(); ++i) slots_[i]->scratch.camera_target.read_pixels();
  for_each_env(size(), [&](int i) { finish_frame(*world_, slots_[i]->state, slots_[i]->scratch, was_reset[i]); });
}

void VectorEnv::reset(std::uint64_t seed) {
  seed_ = seed;
  std::vector<std::uint64_t> seeds(slots_.size());
  for (int i = 0; i < size(); ++i) {
    seeds[i] = episode_seed(seed, i, 0);
    episodes_[i] = 1;
    ended_[i] = false;
  }
  advance(std::vector<bool>(slots_.size(), true), seeds, nullptr);
}

void VectorEnv::step(const std::vector<ChaserCommand>& commands) {
  if (static_cast<int>(commands.size()) != size())
    throw InputError("arguments", "commands",
                     "step needs " + std::to_string(size()) + " commands, got " + std::to_string(commands.size()));
  // Reused every step: no per-step allocation.
  was_reset_.assign(slots_.size(), false);
  seeds_.assign(slots_.size(), 0);
  for (int i = 0; i < size(); ++i) {
    was_reset_[i] = ended_[i];
    if (was_reset_[i]) seeds_[i] = episode_seed(seed_, i, episodes_[i]++);
  }
  advance(was_reset_, seeds_, &commands);
  for (int i = 0; i < size(); ++i) ended_[i] = !was_reset_[i] && (result(i).terminated || result(i).truncated);
}

}  // namespace avt
