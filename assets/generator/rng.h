// Deterministic random numbers for the asset generator.
//
// std::uniform_real_distribution and friends are implementation-defined, so two standard
// libraries may draw different numbers from the same engine. std::mt19937 itself is fully
// specified; we derive every draw from its raw 32-bit output so the generated assets are
// byte-identical on every platform and every run.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <string_view>

namespace avt::assets {

// 32-bit FNV-1a hash of a string; used to derive a per-model seed from the model's name.
std::uint32_t hashName(std::string_view name);

// Draw into named locals, one per statement: function arguments are evaluated in an
// unspecified order, so f(rng.uniform(), rng.uniform()) differs between compilers.
class Rng {
 public:
  // Seeds the engine from hashName(name), so each model owns an independent stream.
  explicit Rng(std::string_view name);

  // Uniform in [lo, hi).
  double uniform(double lo, double hi);
  // Uniform integer in [lo, hi] (both inclusive).
  int integer(int lo, int hi);
  // True with probability p.
  bool chance(double p);
  // Uniformly distributed unit vector (3).
  Eigen::Vector3d unitVector();
  // Raw 32-bit draw, e.g. to seed a noise field.
  std::uint32_t raw();

 private:
  std::mt19937 engine_;
};

}  // namespace avt::assets
