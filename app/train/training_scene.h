#pragma once
// The scenes training episodes cycle through: the base scene (actuator, reward variant and
// step limit applied) once per chosen target, in library order.
#include <vector>

#include "app/train/train_options.h"
#include "engine/scene/scene_spec.h"

namespace avt {

// --targets: train (the 12 training models), eval, all, single:NAME, a comma list of names,
// or scene (the base scene's own targets, unchanged). Throws InputError on a bad choice.
std::vector<SceneSpec> training_scenes(const TrainOptions& options);

// Library model names for train | eval | all | single:NAME | NAME,NAME (InputError otherwise).
std::vector<std::string> target_models(const std::string& choice);

// The name a target goes by in file names and reports: its library model, or its mesh's stem.
std::string target_name(const TargetSpec& target);

}  // namespace avt
