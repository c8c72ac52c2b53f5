// The 18-target library: names, categories, train/eval split and their builders.
#pragma once

#include <string>
#include <vector>

#include "model.h"

namespace avt::assets {

struct TargetSpec {
  std::string name;      // e.g. "capsule_03"; also the file stem and the Rng seed
  std::string category;  // asteroid | capsule | rocket | satellite | station
  bool heldOut = false;  // true for the 6 evaluation targets (paper §II-C)
  Model (*build)(const std::string& name, int variant) = nullptr;
  int variant = 1;  // design number within the category, 1-based
};

// All 18 targets in manifest order.
std::vector<TargetSpec> targetCatalog();

}  // namespace avt::assets
