#include "app/train/network_bench.h"

#include <algorithm>
#include <chrono>
#include <random>

#include "agents/dqn/dqn_learner.h"
#include "agents/dqn/q_model.h"

namespace avt {

namespace {

using Clock = std::chrono::steady_clock;

template <typename Work>
double median_ms(int repeats, Work work) {
  work();  // warm-up: first-call allocations and kernel choices
  std::vector<double> ms;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = Clock::now();
    work();
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

// A replay of random frames, enough to draw minibatches from.
void fill_random(ReplayBuffer& replay, const NetworkSpec& spec, std::mt19937_64& rng) {
  Frame frame(spec.frame_bytes());
  const auto randomise = [&] { std::generate(frame.begin(), frame.end(), [&] { return static_cast<std::uint8_t>(rng()); }); };
  randomise();
  replay.begin_episode(frame);
  for (int i = 0; i < 64; ++i) {
    randomise();
    replay.add_step(i % spec.actions, -1.0f, false, frame);
  }
}

}  // namespace

std::vector<NetworkCost> measure_network_costs(const std::filesystem::path& folder, int repeats) {
  std::filesystem::create_directories(folder);
  std::vector<NetworkCost> costs;
  for (QNetKind kind : {QNetKind::ConvNet, QNetKind::ResNet18, QNetKind::ResNet34, QNetKind::ResNet50}) {
    NetworkSpec spec;
    spec.net = kind;
    spec.resolution_px = default_resolution_px(kind);
    NetworkCost cost;
    cost.net = to_string(kind);
    cost.resolution_px = spec.resolution_px;
    // Forward at batch 1 on an untrained model, saved for the decision-rate run.
    const QModel model(spec);
    cost.parameters = model.parameter_count();
    cost.model = folder / (cost.net + ".avtdqn");
    model.save(cost.model, {{"untrained", true}});
    const std::vector<std::uint8_t> state(spec.state_bytes(), 128);
    cost.forward_ms = median_ms(repeats, [&] { model.q_values(state.data()); });
    // One TD update at the paper's batch size.
    std::mt19937_64 rng(1);
    ReplayBuffer replay(spec, 256);
    fill_random(replay, spec, rng);
    ReplayBatch batch;
    replay.sample(32, rng, batch);
    DqnLearner learner(spec, LearnerConfig{}, 1);
    cost.update_ms = median_ms(std::max(3, repeats / 10), [&] { learner.update(batch); });
    costs.push_back(cost);
  }
  return costs;
}

}  // namespace avt
