#pragma once
// The fixed PID gains shared by the PBVS baseline and the oracle: one set per actuator mode,
// chosen once on training targets (agents/pbvs/README.md) and never tuned per target.
#include "agents/pbvs/pid_controller.h"
#include "engine/scene/scene_spec.h"

namespace avt {

// Gains for the chaser's actuator mode, saturated at its bound (50 N, 5 m/s or 0.5 m).
PidGains pbvs_gains(const ChaserSpec& chaser);

}  // namespace avt
