#include "app/studio/sim/q_history.h"

#include <algorithm>

namespace avt {

int greedy_of(const QDecision& d) { return static_cast<int>(std::max_element(d.q.begin(), d.q.end()) - d.q.begin()); }

void QHistory::record(int step, int action, double error_m, const std::vector<double>& q_values) {
  if (q_values.size() != static_cast<std::size_t>(kActionCount)) return;
  QDecision row;
  row.step = step;
  row.action = action;
  row.error_m = error_m;
  std::copy(q_values.begin(), q_values.end(), row.q.begin());
  if (rows_.size() == capacity_) rows_.erase(rows_.begin());
  rows_.push_back(row);
}

}  // namespace avt
