#pragma once
// What every `avt train` learner (DQN, DAgger, recurrent TD3) shares about a run: the seeds
// of its warm-up and training episodes, its decay schedules, folder names and the prepared
// run folder.
#include <cstdint>
#include <random>
#include <string>

#include <nlohmann/json.hpp>

#include "app/train/train_options.h"
#include "engine/scene/scene_spec.h"

namespace avt {

// Seed of warm-up episode `w` of a run resumed at `first_episode` (0 when fresh), and of
// training episode `episode`: their own protocol streams, apart from avt eval's.
std::uint64_t warmup_seed(std::uint64_t base, long w, int first_episode);
std::uint64_t episode_seed(std::uint64_t base, int episode);

// Share of the decay done at `episode`: linear to 1 over --eps-decay episodes, then flat.
double decay_progress(const TrainOptions& options, int episode);
// Exploration (epsilon, or the action noise's std): from --eps-start to --eps-end over the decay.
double epsilon_at(const TrainOptions& options, int episode);

// "ep0042": the folder and file stem of the evaluation after `episode` episodes.
std::string episode_folder(int episode);
// The library model a scene tracks, or the scene's name for a mesh file.
std::string target_label(const SceneSpec& scene);

// What a checkpoint restores besides the networks and the optimiser.
struct TrainingCounters {
  int episode = 0;                // training episodes finished
  long env_steps = 0;             // warm-up included
  long updates = 0;               // optimiser steps
  double wall_s = 0;              // s spent by the run's earlier parts
  nlohmann::json best = nullptr;  // the best validation so far: {episode, ael, aer, wall_s}
};
// The run state every learner's checkpoint stores: the counters, the exploration stream and
// the command; restored_counters is its inverse, and puts the stream back into `rng`.
nlohmann::json checkpoint_state(const TrainingCounters& counters, const std::mt19937_64& rng,
                                const std::string& command);
TrainingCounters restored_counters(const nlohmann::json& state, std::mt19937_64& rng);

// The run folder made ready (models/, command.txt) and SIGINT caught; the command it holds.
std::string prepared_run_folder(const TrainOptions& options);

}  // namespace avt
