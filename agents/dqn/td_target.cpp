#include "agents/dqn/td_target.h"

namespace avt {

torch::Tensor td_targets(const torch::Tensor& rewards, const torch::Tensor& terminal, const torch::Tensor& next_q,
                         double gamma) {
  const torch::Tensor next_value = std::get<0>(next_q.max(1));
  return rewards + gamma * (1.0 - terminal) * next_value;
}

torch::Tensor td_targets(const torch::Tensor& returns, const torch::Tensor& terminal, const torch::Tensor& next_q_target,
                         const torch::Tensor& discounts, const torch::Tensor& next_q_online) {
  const torch::Tensor chooser = next_q_online.defined() ? next_q_online : next_q_target;
  const torch::Tensor best = std::get<1>(chooser.max(1)).unsqueeze(1);
  const torch::Tensor next_value = next_q_target.gather(1, best).squeeze(1);
  return returns + discounts * (1.0 - terminal) * next_value;
}

}  // namespace avt
