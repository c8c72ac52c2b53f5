#include "engine/orbit/propellant.h"

#include <cmath>

#include "engine/orbit/earth.h"

namespace avt {

double propellant_kg(double initial_mass_kg, double delta_v_mps, double isp_s) {
  // expm1 keeps the small burns of one episode exact to the last digits.
  return -initial_mass_kg * std::expm1(-delta_v_mps / (isp_s * kStandardGravity_mps2));
}

}  // namespace avt
