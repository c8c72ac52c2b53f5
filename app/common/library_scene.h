#pragma once
// A base scene narrowed to one library model: what evaluation, training and the studies run
// each target of a protocol in.
#include <string>

#include "engine/scene/scene_spec.h"

namespace avt {

// The base scene with library model `model` as its only target, named "<base>_<model>".
SceneSpec scene_with_model(const SceneSpec& base, const std::string& model);

}  // namespace avt
