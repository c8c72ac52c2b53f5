#pragma once
// The CPU cost of each Q-network at its default resolution (RGB-D, history 4), for
// `avt bench --dqn`: forward time at batch 1 and the time of one Adam step at batch 32.
// Decisions per second through the agent (encode + forward + argmax) are measured by
// avt bench itself on model files written here.
#include <filesystem>
#include <string>
#include <vector>

namespace avt {

struct NetworkCost {
  std::string net;              // convnet, resnet18, ...
  int resolution_px = 0;        // px, input side
  long parameters = 0;          // trainable weights
  double forward_ms = 0;        // ms, median of one batch-1 forward pass
  double update_ms = 0;         // ms, median of one TD update (target + online forward, backward, Adam), batch 32
  std::filesystem::path model;  // an untrained model file of this network (for dqn:PATH)
};

// Measures every network; writes the untrained model files into `folder`.
std::vector<NetworkCost> measure_network_costs(const std::filesystem::path& folder, int repeats);

}  // namespace avt
