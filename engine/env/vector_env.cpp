#include "engine/env/vector_env.h"

#include <cmath>
#include <exception>
#include <mutex>
#include <opencv2/core/utility.hpp>
#include <stdexcept>

#include "engine/env/gpu_world.h"

namespace avt {

namespace {

// splitmix64 (Steele, Lea and Flood 2014): a good 64-bit mixer for derived seeds.
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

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
  return splitmix64(splitmix64(splitmix64(seed) ^ static_cast<std::uint64_t>(env)) ^ episode);
}

// One framebuffer of cols x rows camera tiles, read back once per step.
struct VectorEnv::Batch {
  int cols = 1;
  RenderTarget target;
  std::vector<std::vector<DrawItem>> items;
  std::vector<TiledView> views;

  Batch(const CompiledWorld& world, int n)
      : cols(static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))))),
        target((world.gpu().renderer.context().make_current(), cols * world.intrinsics().width_px),
               ((n + cols - 1) / cols) * world.intrinsics().height_px),
        items(static_cast<std::size_t>(n)),
        views(static_cast<std::size_t>(n)) {}

  PixelRect tile_rect(int i, const Intrinsics& k) const {
    return {(i % cols) * k.width_px, (i / cols) * k.height_px, k.width_px, k.height_px};
  }
};

VectorEnv::~VectorEnv() = default;

VectorEnv::VectorEnv(const SceneSpec& scene, int num_envs, bool batch_render) {
  if (num_envs < 1) throw std::invalid_argument("num_envs must be at least 1 (got " + std::to_string(num_envs) + ")");
  world_ = CompiledWorld::compile(scene);
  for (int i = 0; i < num_envs; ++i) envs_.push_back(std::make_unique<Environment>(world_));
  episodes_.assign(envs_.size(), 0);
  ended_.assign(envs_.size(), false);
  if (batch_render) batch_ = std::make_unique<Batch>(*world_, num_envs);
}

void VectorEnv::render_batch(const std::vector<bool>& was_reset) {
  Batch& b = *batch_;
  const Intrinsics& k = world_->intrinsics();
  for (int i = 0; i < size(); ++i) {
    const PixelRect tile = b.tile_rect(i, k);
    envs_[i]->camera_view(b.items[i], b.views[i].lighting);
    b.views[i].items = &b.items[i];
    b.views[i].x_px = tile.x;
    b.views[i].y_px = tile.y;
  }
  world_->gpu().renderer.draw_tiles(b.target, k, b.views);
  b.target.read_pixels();
  for_each_env(size(), [&](int i) {
    if (was_reset[i]) envs_[i]->finish_reset(b.target, b.tile_rect(i, k));
    else envs_[i]->finish_step(b.target, b.tile_rect(i, k));
  });
}

// Physics and the work after the read-back run in parallel; the cameras are drawn on this
// thread, in the one GL context.
void VectorEnv::advance(const std::vector<bool>& was_reset, const std::vector<std::uint64_t>& seeds,
                        const std::vector<ChaserCommand>* commands) {
  for_each_env(size(), [&](int i) {
    if (was_reset[i]) envs_[i]->reset_physics(seeds[i]);
    else envs_[i]->step_physics((*commands)[i]);
  });
  if (batch_) {
    render_batch(was_reset);
    return;
  }
  for (int i = 0; i < size(); ++i) envs_[i]->draw_camera();
  for_each_env(size(), [&](int i) {
    if (was_reset[i]) envs_[i]->finish_reset();
    else envs_[i]->finish_step();
  });
}

void VectorEnv::reset(std::uint64_t seed) {
  seed_ = seed;
  std::vector<std::uint64_t> seeds(envs_.size());
  for (int i = 0; i < size(); ++i) {
    seeds[i] = episode_seed(seed, i, 0);
    episodes_[i] = 1;
    ended_[i] = false;
  }
  advance(std::vector<bool>(envs_.size(), true), seeds, nullptr);
}

void VectorEnv::step(const std::vector<ChaserCommand>& commands) {
  if (static_cast<int>(commands.size()) != size())
    throw std::invalid_argument("step needs " + std::to_string(size()) + " commands, got " +
                                std::to_string(commands.size()));
  // Reused every step: no per-step allocation.
  was_reset_.assign(envs_.size(), false);
  seeds_.assign(envs_.size(), 0);
  for (int i = 0; i < size(); ++i) {
    was_reset_[i] = ended_[i];
    if (was_reset_[i]) seeds_[i] = episode_seed(seed_, i, episodes_[i]++);
  }
  advance(was_reset_, seeds_, &commands);
  for (int i = 0; i < size(); ++i) ended_[i] = !was_reset_[i] && (result(i).terminated || result(i).truncated);
}

}  // namespace avt
