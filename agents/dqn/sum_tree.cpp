#include "agents/dqn/sum_tree.h"

#include <cassert>

namespace avt {

SumTree::SumTree(std::size_t leaves) : leaves_(leaves), first_leaf_(1) {
  while (first_leaf_ < leaves) first_leaf_ *= 2;
  nodes_.assign(2 * first_leaf_, 0.0);
}

void SumTree::set(std::size_t leaf, double priority) {
  assert(leaf < leaves_ && priority >= 0);
  std::size_t node = first_leaf_ + leaf;
  const double change = priority - nodes_[node];
  for (; node >= 1; node /= 2) nodes_[node] += change;
}

std::size_t SumTree::find(double mass) const {
  std::size_t node = 1;
  // Descend: left when the mass falls within the left subtree's sum, else right with the rest.
  while (node < first_leaf_) {
    const double left = nodes_[2 * node];
    if (mass < left || nodes_[2 * node + 1] <= 0) {
      node = 2 * node;
    } else {
      mass -= left;
      node = 2 * node + 1;
    }
  }
  const std::size_t leaf = node - first_leaf_;
  return leaf < leaves_ ? leaf : leaves_ - 1;
}

}  // namespace avt
