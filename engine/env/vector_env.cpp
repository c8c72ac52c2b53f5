#include "engine/env/vector_env.h"

#include <cmath>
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

}  // namespace

std::uint64_t VectorEnv::episode_seed(std::uint64_t seed, int env, std::uint64_t episode) {
  return splitmix64(splitmix64(splitmix64(seed) ^ static_cast<std::uint64_t>(env)) ^ episode);
}

// One framebuffer of cols x rows camera tiles, and the images one read-back fills.
struct VectorEnv::Batch {
  int cols = 1;
  RenderTarget target;
  CameraImages images;  // the whole framebuffer
  CameraImages tile;    // views into `images` for one environment
  std::vector<std::vector<DrawItem>> items;
  std::vector<TiledView> views;

  Batch(const CompiledWorld& world, int n)
      : cols(static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))))),
        target((world.gpu().renderer.context().make_current(), cols * world.intrinsics().width_px),
               ((n + cols - 1) / cols) * world.intrinsics().height_px),
        items(static_cast<std::size_t>(n)),
        views(static_cast<std::size_t>(n)) {}

  cv::Rect tile_rect(int i, const Intrinsics& k) const {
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
    const cv::Rect tile = b.tile_rect(i, k);
    envs_[i]->camera_view(b.items[i], b.views[i].lighting);
    b.views[i].items = &b.items[i];
    b.views[i].x_px = tile.x;
    b.views[i].y_px = tile.y;
  }
  world_->gpu().renderer.draw_tiles(b.target, k, b.views);
  b.target.read_back(k, b.images);
  for (int i = 0; i < size(); ++i) {
    const cv::Rect tile = b.tile_rect(i, k);
    b.tile.rgb = b.images.rgb(tile);
    b.tile.depth_m = b.images.depth_m(tile);
    b.tile.mask = b.images.mask(tile);
    if (was_reset[i]) envs_[i]->finish_reset(b.tile);
    else envs_[i]->finish_step(b.tile);
  }
}

void VectorEnv::reset(std::uint64_t seed) {
  seed_ = seed;
  for (int i = 0; i < size(); ++i) {
    if (batch_) envs_[i]->reset_physics(episode_seed(seed, i, 0));
    else envs_[i]->reset(episode_seed(seed, i, 0));
    episodes_[i] = 1;
    ended_[i] = false;
  }
  if (batch_) render_batch(std::vector<bool>(envs_.size(), true));
}

void VectorEnv::step(const std::vector<ChaserCommand>& commands) {
  if (static_cast<int>(commands.size()) != size())
    throw std::invalid_argument("step needs " + std::to_string(size()) + " commands, got " +
                                std::to_string(commands.size()));
  std::vector<bool> was_reset(envs_.size(), false);
  for (int i = 0; i < size(); ++i) {
    was_reset[i] = ended_[i];
    const std::uint64_t seed = ended_[i] ? episode_seed(seed_, i, episodes_[i]++) : 0;
    if (batch_) {
      was_reset[i] ? envs_[i]->reset_physics(seed) : envs_[i]->step_physics(commands[i]);
    } else {
      was_reset[i] ? void(envs_[i]->reset(seed)) : void(envs_[i]->step(commands[i]));
    }
  }
  if (batch_) render_batch(was_reset);
  for (int i = 0; i < size(); ++i) ended_[i] = !was_reset[i] && (result(i).terminated || result(i).truncated);
}

}  // namespace avt
