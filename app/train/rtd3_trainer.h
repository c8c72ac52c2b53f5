#pragma once
// `avt train --learner rtd3`: the recurrent, continuous row of issue 30 (RAMAVT's design,
// agents/rtd3/README.md). A TD3 learner whose actor reads a window of RGB-D frames through a
// GRU and flies continuous commands (Box(-1, 1, 3)), whose twin critics read the true relative
// state during training only. The run folder holds what the DQN trainer's does (trainer.h),
// with .avtrtd3 files: model.avtrtd3 (rtd3:PATH flies it), model_selected.avtrtd3,
// checkpoint.avtrtd3, models/epNNNN.avtrtd3, log.csv, eval.csv, curves.png, summary.json.
#include "app/train/train_options.h"
#include "app/train/trainer.h"

namespace avt {

// Throws InputError on options the learner does not take (--teacher, --per, --n-step other
// than 1, --input color), a bad base scene or an unusable checkpoint.
TrainResult train_rtd3(const TrainOptions& options);

}  // namespace avt
