#include "app/train/training_schedule.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "app/common/interrupt.h"
#include "engine/env/episode_seeds.h"
#include "engine/io/atomic_file.h"

namespace avt {

namespace {
std::uint64_t training_seed(std::uint64_t base, std::uint64_t offset, long index) {
  return protocol_seed(base, offset, static_cast<std::uint64_t>(index));
}
}  // namespace

std::uint64_t warmup_seed(std::uint64_t base, long w, int first_episode) {
  return training_seed(base, kWarmupSeedOffset, w + first_episode * 1000L);
}

std::uint64_t episode_seed(std::uint64_t base, int episode) { return training_seed(base, kTrainingSeedOffset, episode); }

double decay_progress(const TrainOptions& o, int episode) {
  const int decay = o.epsilon_decay_episodes > 0 ? o.epsilon_decay_episodes : std::max(1, o.episodes / 2);
  return std::min(1.0, static_cast<double>(episode) / decay);
}

double epsilon_at(const TrainOptions& o, int episode) {
  return o.epsilon_start + (o.epsilon_end - o.epsilon_start) * decay_progress(o, episode);
}

std::string episode_folder(int episode) {
  char name[16];
  std::snprintf(name, sizeof name, "ep%04d", episode);
  return name;
}

std::string target_label(const SceneSpec& scene) {
  return scene.targets[0].model.empty() ? scene.name : scene.targets[0].model;
}

std::string prepared_run_folder(const TrainOptions& o) {
  const std::filesystem::path out(o.out);
  create_output_folder(out / "models");
  const std::string command = train_command_line(o);
  write_file_atomically(out / "command.txt", command + (o.resume ? " --resume" : "") + "\n");
  install_interrupt_handler();
  return command;
}

}  // namespace avt
