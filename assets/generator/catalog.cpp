#include "catalog.h"

#include <cstdio>

#include "model_builders.h"

namespace avt::assets {

std::vector<TargetSpec> targetCatalog() {
  // Category, builder, number of designs and which numbers are held out for evaluation.
  struct Category {
    const char* name;
    Model (*build)(const std::string&, int);
    int count;
    int firstHeldOut;  // designs with this number or higher are in the eval split
  };
  static constexpr Category kCategories[] = {{"asteroid", buildAsteroid, 6, 5},
                                             {"capsule", buildCapsule, 3, 3},
                                             {"rocket", buildRocket, 3, 3},
                                             {"satellite", buildSatellite, 3, 3},
                                             {"station", buildStation, 3, 3}};
  std::vector<TargetSpec> specs;
  for (const Category& c : kCategories) {
    for (int variant = 1; variant <= c.count; ++variant) {
      char name[64];
      std::snprintf(name, sizeof name, "%s_%02d", c.name, variant);
      specs.push_back(TargetSpec{name, c.name, variant >= c.firstHeldOut, c.build, variant});
    }
  }
  return specs;
}

}  // namespace avt::assets
