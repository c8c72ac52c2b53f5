#pragma once
// The rocket equation: what a delta-v costs in propellant.
namespace avt {

// kg of propellant that a vehicle of initial mass `initial_mass_kg` burns for `delta_v_mps`
// with a specific impulse of `isp_s` (s): m0 (1 - exp(-dv / (Isp g0))) (Tsiolkovsky).
double propellant_kg(double initial_mass_kg, double delta_v_mps, double isp_s);

}  // namespace avt
