#pragma once
// The TD target of paper Eq. 12: y = r + gamma * max_a' Q(s', a'; theta-) for a transition
// that did not terminate, y = r for one that did. Truncated episodes (1000 steps) are not
// terminal: their last state is bootstrapped like any other. Torch header (agents/dqn only).
#include <torch/torch.h>

namespace avt {

// rewards, terminal: (B); next_q: (B x A) from the target network. Returns (B).
torch::Tensor td_targets(const torch::Tensor& rewards, const torch::Tensor& terminal, const torch::Tensor& next_q,
                         double gamma);

// The general form: y = R + discount * (1 - terminal) * Q(s', a*; theta-), with `discounts`
// (B) the gamma^k of each sample's k-step return. a* is argmax_a' of `next_q_online` (B x A,
// Double DQN: the online network chooses, the target network evaluates; van Hasselt et al.
// 2016) when it is defined, else of `next_q_target` itself (Eq. 12).
torch::Tensor td_targets(const torch::Tensor& returns, const torch::Tensor& terminal, const torch::Tensor& next_q_target,
                         const torch::Tensor& discounts, const torch::Tensor& next_q_online);

}  // namespace avt
