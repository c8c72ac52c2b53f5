#pragma once
// Parses --perturb: none, noise, delay, blur1..blurN (N the scene's highest blur_level), or a
// comma list of them.
#include <string>

#include "engine/scene/scene_spec.h"

namespace avt {

// The items --perturb takes, as help and errors list them ("none, noise, delay, blur1..blur4").
std::string perturbation_names();
// Throws InputError naming --perturb on an unknown item.
PerturbationSpec parse_perturbations(const std::string& list, PerturbationSpec base = {});
// The canonical text of a perturbation set ("none", "noise+delay+blur3").
std::string describe_perturbations(const PerturbationSpec& spec);

}  // namespace avt
