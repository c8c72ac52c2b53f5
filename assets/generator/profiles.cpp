#include "profiles.h"

#include <cmath>

namespace avt::assets {

void appendArc(std::vector<ProfilePoint>& profile, double rc, double zc, double ar, double az,
               double a0, double a1, int steps, bool includeStart, int surface) {
  for (int k = includeStart ? 0 : 1; k <= steps; ++k) {
    const double a = a0 + (a1 - a0) * k / steps;
    double r = rc + ar * std::cos(a);
    if (std::abs(r) < 1e-6) r = 0.0;
    profile.push_back(
        ProfilePoint{r, zc + az * std::sin(a), true, k == (includeStart ? 0 : 1) ? surface : -1});
  }
}

void appendBell(std::vector<ProfilePoint>& profile, double exitR, double zExit, double throatR,
                double zThroat, int steps, int surface) {
  for (int k = 0; k <= steps; ++k) {
    // f runs 0 at the exit to 1 at the throat; the radius follows a square-root flare.
    const double f = static_cast<double>(k) / steps;
    const double r = throatR + (exitR - throatR) * std::sqrt(1.0 - f);
    profile.push_back(ProfilePoint{r, zExit + (zThroat - zExit) * f, k > 0, k == 0 ? surface : -1});
  }
}

}  // namespace avt::assets
