#pragma once
// A sum tree over n non-negative priorities: set one in O(log n), and find the leaf where a
// running sum crosses a value in O(log n). Prioritized replay (Schaul et al. 2016) samples
// transitions in proportion to their priority with it.
#include <cstddef>
#include <vector>

namespace avt {

class SumTree {
 public:
  explicit SumTree(std::size_t leaves);

  void set(std::size_t leaf, double priority);  // priority >= 0
  double get(std::size_t leaf) const { return nodes_[first_leaf_ + leaf]; }
  double total() const { return nodes_[1]; }
  // The leaf i with sum(priorities[0..i)) <= mass < sum(priorities[0..i]); mass in [0, total()).
  std::size_t find(double mass) const;
  std::size_t leaves() const { return leaves_; }

 private:
  std::size_t leaves_;
  std::size_t first_leaf_;     // index of leaf 0 in nodes_ (a power of two)
  std::vector<double> nodes_;  // 1-based heap: node k has children 2k and 2k + 1
};

}  // namespace avt
