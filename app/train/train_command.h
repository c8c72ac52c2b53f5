#pragma once
// `avt train`: the command line of the DQN trainer (app/train/trainer.h).
#include <CLI/CLI.hpp>

#include "app/train/train_options.h"

namespace avt {

void add_train_command(CLI::App& app, TrainOptions& options);
int train_command(const TrainOptions& options);

}  // namespace avt
