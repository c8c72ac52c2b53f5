#pragma once
// The 11 discrete translational actions of SNCOAT/DRLAVT, in the chaser body frame B.
#include <Eigen/Core>
#include <array>

#include "engine/env/chaser_command.h"
#include "engine/scene/scene_spec.h"

namespace avt {

inline constexpr int kActionCount = 11;

// Unit directions: 0 none, 1/2 +-x, 3/4 +-y, 5/6 +-z, 7..10 the xy diagonals (DESIGN.md).
const std::array<Eigen::Vector3d, kActionCount>& action_directions();

// One unit is the maximum force (force), maximum speed (velocity) or one step (position).
double action_unit(const ChaserSpec& chaser);

// The command that discrete action `action` (0..10) stands for.
ChaserCommand command_from_action(int action, const ChaserSpec& chaser);

// The command a continuous action a in [-1, 1]^3 stands for: a times the actuator's bound per
// axis of B (action_unit). Components outside [-1, 1] are clipped; action stays -1.
ChaserCommand command_from_continuous(const Eigen::Vector3d& a, const ChaserSpec& chaser);

// The length of a continuous action: 3 (translation), or 6 when chaser.attitude is controlled
// (translation, then the turn: Box(-1, 1, (6,))).
int continuous_action_size(const ChaserSpec& chaser);

// rad, the turn of C a continuous action's last three components b in [-1, 1]^3 stand for:
// b times the turn at the edge of the attitude loop's linear band, 2 zeta w_max / w_n, per axis
// of C (clipped like the translation), so that b asks the loop for a body rate of b w_max
// (engine/physics/attitude_controller.h): holding b = 1 turns at the rate bound.
Eigen::Vector3d turn_from_continuous(const Eigen::Vector3d& b, const ChaserSpec& chaser);

// The command of a whole continuous action `a` of continuous_action_size(chaser) numbers.
ChaserCommand command_from_continuous_action(const double* a, const ChaserSpec& chaser);

}  // namespace avt
