#include "agents/dqn/td_target.h"

namespace avt {

torch::Tensor td_targets(const torch::Tensor& rewards, const torch::Tensor& terminal, const torch::Tensor& next_q,
                         double gamma) {
  const torch::Tensor next_value = std::get<0>(next_q.max(1));
  return rewards + gamma * (1.0 - terminal) * next_value;
}

}  // namespace avt
