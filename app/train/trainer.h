#pragma once
// `avt train`: DQN training (paper §IV, Table 4) over the chosen targets, cycling them one
// episode each, with checkpoints, logs, curves and validation runs in the run folder:
//   command.txt, options.json   what was asked (command.txt reruns it)
//   log.csv                     one row per training episode
//   eval.csv, eval/epNNNN/      validation runs (avt eval's files) on training targets with seeds
//                               disjoint from every protocol's, every eval_every episodes
//   model_selected.avtdqn       the best validation model; selection.json says which and why
//   heldout/                    with --test-selected: the held-out protocol, once, on that model
//   checkpoint.avtdqn           both networks, Adam and the counters: what --resume reads
//   model.avtdqn                the online network alone: what dqn:PATH loads
//   models/epNNNN.avtdqn        the model at each evaluation
//   curves.png, summary.json    paper Fig. 14 curves; totals, timings and replay memory
#include <cstddef>
#include <filesystem>

#include "app/train/train_options.h"

namespace avt {

// The run folder's two model files (above).
inline constexpr const char* kFinalModelFile = "model.avtdqn";
inline constexpr const char* kSelectedModelFile = "model_selected.avtdqn";

struct TrainResult {
  int episodes_done = 0;        // training episodes finished, earlier runs included
  long env_steps = 0;           // environment steps, warm-up included
  long updates = 0;             // Adam steps
  double wall_s = 0;            // s, this run plus the runs it resumed
  bool interrupted = false;     // stopped by SIGINT/SIGTERM (a checkpoint was written)
  std::size_t replay_bytes = 0; // bytes held by the replay buffer
  std::filesystem::path model;  // the final model file
};

// Throws InputError on bad options, a bad base scene or an unusable checkpoint.
TrainResult train_dqn(const TrainOptions& options);

}  // namespace avt
