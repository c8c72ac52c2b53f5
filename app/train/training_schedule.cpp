#include "app/train/training_schedule.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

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

nlohmann::json checkpoint_state(const TrainingCounters& c, const std::mt19937_64& rng, const std::string& command) {
  return {{"episode", c.episode}, {"env_steps", c.env_steps}, {"updates", c.updates}, {"wall_s", c.wall_s},
          {"rng", (std::ostringstream() << rng).str()}, {"command", command}, {"best_validation", c.best}};
}

TrainingCounters restored_counters(const nlohmann::json& state, std::mt19937_64& rng) {
  std::istringstream(state.at("rng").get<std::string>()) >> rng;
  return {state.at("episode").get<int>(), state.at("env_steps").get<long>(), state.at("updates").get<long>(),
          state.at("wall_s").get<double>(), state.value("best_validation", nlohmann::json())};
}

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
