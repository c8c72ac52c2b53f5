#pragma once
// The TD target of paper Eq. 12: y = r + gamma * max_a' Q(s', a'; theta-) for a transition
// that did not terminate, y = r for one that did. Truncated episodes (1000 steps) are not
// terminal: their last state is bootstrapped like any other. Torch header (agents/dqn only).
#include <torch/torch.h>

namespace avt {

// rewards, terminal: (B); next_q: (B x A) from the target network. Returns (B).
torch::Tensor td_targets(const torch::Tensor& rewards, const torch::Tensor& terminal, const torch::Tensor& next_q,
                         double gamma);

}  // namespace avt
