#pragma once
// The agent's Q-values at every decision of this episode, for the Study panel's actions x time
// heatmap and its dump (the rows `avt study qmap` records, app/study/qmap_study.h). The
// greedy action is the argmax of the row; the chosen one may differ (an epsilon-greedy agent,
// a switched agent, a manual override).
#include <cstddef>
#include <vector>

#include "app/study/qmap_study.h"

namespace avt {

// The greedy action of a decision's Q-values (the first of equal maxima, as the DQN takes it).
int greedy_of(const QDecision& decision);

class QHistory {
 public:
  explicit QHistory(std::size_t capacity = 100000) : capacity_(capacity) {}
  void clear() { rows_.clear(); }
  // A decision made at `step` and the error after the step it led to; agents without 11
  // Q-values record nothing.
  void record(int step, int action, double error_m, const std::vector<double>& q_values);
  // Oldest first; the oldest rows go beyond `capacity` (memory bound for endless episodes).
  const std::vector<QDecision>& rows() const { return rows_; }

 private:
  std::size_t capacity_;  // rows kept
  std::vector<QDecision> rows_;
};

}  // namespace avt
