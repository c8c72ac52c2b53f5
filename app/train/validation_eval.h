#pragma once
// The checks of a training run, kept apart from the test set:
// - validation, every eval_every episodes: the greedy policy on training targets (--validate)
//   with seeds disjoint from every evaluation protocol's, which chooses the model;
// - the held-out test, once, on the chosen model (--test-selected): the Table 2 protocol.
// Each writes avt eval's files into its own folder.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/eval/metrics.h"
#include "app/train/train_options.h"

namespace avt {

// Base seed of validation episodes: evaluation_seed(base, t, r) (engine/env/episode_seeds.h) lands far above the protocols'
// seeds (base 0 for every experiment) and the training episodes' (app/train/trainer.cpp).
inline constexpr std::uint64_t kValidationSeedBase = 900001;

// The validation targets --validate names: "train" (all 12 training targets) or a comma list
// of training-split models. InputError naming --validate for a held-out or unknown model.
std::string validation_targets(const std::string& spec);

// `agent_prefix` says which agent flies the model file: "dqn:" or "rtd3:".
Aggregate evaluate_validation(const TrainOptions& options, const std::filesystem::path& model,
                              const std::filesystem::path& out, const std::string& agent_prefix = "dqn:");

// --test-selected at a run's end: the one held-out run (6 held-out targets x 20 repeats, base
// seed 0, full-length episodes) on `selected`, into `out`, only when the run was not interrupted
// and validation chose a model; its figures for summary.json (null when not run).
nlohmann::json held_out_test_summary(const TrainOptions& options, bool interrupted,
                                     const std::filesystem::path& selected, const std::filesystem::path& out,
                                     const std::string& agent_prefix = "dqn:");

// Whether validation result `a` beats `b`: higher AEL, then higher AER.
bool better_validation(const Aggregate& a, const Aggregate& b);

}  // namespace avt
