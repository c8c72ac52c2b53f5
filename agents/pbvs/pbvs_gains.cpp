#include "agents/pbvs/pbvs_gains.h"

#include "engine/env/action_set.h"

namespace avt {

PidGains pbvs_gains(const ChaserSpec& chaser) {
  PidGains g;
  switch (chaser.actuator) {
    // Double integrator (x'' = u/m): a PD, close to critically damped for 113.9 kg. It already
    // follows a constant-velocity target with zero steady error, so no I term is needed.
    case ActuatorMode::Force:
      g.kp = 30;                    // N/m
      g.kd = 120;                   // N s/m
      g.ki = 0;                     // N/(m s)
      g.integral_limit = 0;         // N
      g.derivative_filter_s = 0.2;  // s
      break;
    // Single integrator (x' = u): P sets the pull-in rate, a small I removes the lag behind a
    // drifting target (v/kp otherwise).
    case ActuatorMode::Velocity:
      g.kp = 1.0;              // (m/s)/m
      g.ki = 0.1;              // (m/s)/(m s)
      g.kd = 0;                // (m/s)/(m/s)
      g.integral_limit = 1.0;  // m/s
      break;
    // Displacement per period, quantised to a discrete action by the servo: move the whole
    // error in one period (dead-beat), at most one 0.5 m step.
    case ActuatorMode::Position:
      g.kp = 1.0;  // m/m
      break;
  }
  g.output_limit = action_unit(chaser);
  return g;
}

}  // namespace avt
