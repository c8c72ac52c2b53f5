// Output shapes of every Q-network for every input, and the ConvNet at other resolutions.
#include "agents/dqn/q_network.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "engine/io/input_error.h"

namespace avt {
namespace {

NetworkSpec spec_of(QNetKind net, QInput input, int resolution_px) {
  NetworkSpec spec;
  spec.net = net;
  spec.input = input;
  spec.resolution_px = resolution_px;
  return spec;
}

TEST(QNetwork, EveryNetworkAndInputGivesElevenValuesPerState) {
  torch::NoGradGuard no_grad;
  for (QNetKind net : {QNetKind::ConvNet, QNetKind::ResNet18, QNetKind::ResNet34, QNetKind::ResNet50})
    for (QInput input : {QInput::Color, QInput::Rgbd}) {
      const NetworkSpec spec = spec_of(net, input, default_resolution_px(net));
      const QNetworkPtr network = make_q_network(spec);
      network->eval();
      const int channels = input == QInput::Rgbd ? 16 : 12;  // 4 frames x (RGB-D | RGB)
      EXPECT_EQ(spec.input_channels(), channels);
      const torch::Tensor q = network->forward(torch::rand({2, channels, spec.resolution_px, spec.resolution_px}));
      EXPECT_EQ(q.sizes().vec(), (std::vector<std::int64_t>{2, 11})) << to_string(net) << " " << to_string(input);
      EXPECT_TRUE(torch::isfinite(q).all().item<bool>());
    }
}

TEST(QNetwork, ConvNetTakesOtherResolutionsAndHistories) {
  torch::NoGradGuard no_grad;
  for (int side : {32, 48, 84, 128})
    for (int history : {1, 4}) {
      NetworkSpec spec = spec_of(QNetKind::ConvNet, QInput::Rgbd, side);
      spec.history = history;
      const torch::Tensor q = make_q_network(spec)->forward(torch::rand({3, spec.input_channels(), side, side}));
      EXPECT_EQ(q.sizes().vec(), (std::vector<std::int64_t>{3, 11})) << side << " px, history " << history;
    }
}

TEST(QNetwork, DuelingHeadIsRecordedInTheSpecAndKeepsOlderFilesReadable) {
  NetworkSpec spec;
  spec.resolution_px = 32;
  spec.dueling = true;
  const nlohmann::json json = to_json(spec);
  EXPECT_EQ(json.at("dueling"), true);
  EXPECT_TRUE(network_spec_from_json(json, "test").dueling);
  // A header written before the dueling head has no such key: a plain head.
  NetworkSpec plain = spec;
  plain.dueling = false;
  EXPECT_FALSE(to_json(plain).contains("dueling"));
  EXPECT_FALSE(network_spec_from_json(to_json(plain), "test").dueling);
  // The dueling ConvNet gives 11 values per state and has the extra value layer.
  const QNetworkPtr network = make_q_network(spec);
  network->eval();
  const torch::Tensor q = network->forward(torch::rand({2, spec.input_channels(), 32, 32}));
  EXPECT_EQ(q.sizes(), (std::vector<std::int64_t>{2, 11}));
  EXPECT_GT(network->named_parameters().size(), make_q_network(plain)->named_parameters().size());
}

TEST(QNetwork, AuxiliaryHeadSharesTheFeaturesAndLeavesTheActionValuesAlone) {
  NetworkSpec spec;
  spec.resolution_px = 32;
  spec.aux_outputs = 3;
  EXPECT_EQ(to_json(spec).at("aux_outputs"), 3);
  EXPECT_EQ(network_spec_from_json(to_json(spec), "test").aux_outputs, 3);
  NetworkSpec plain = spec;
  plain.aux_outputs = 0;
  EXPECT_FALSE(to_json(plain).contains("aux_outputs"));  // older files compare as before
  nlohmann::json resnet = to_json(spec);
  resnet["net"] = "resnet18";
  EXPECT_THROW(network_spec_from_json(resnet, "test"), InputError);
  // One pass gives both outputs, and its Q-values are those of the acting forward.
  const QNetworkPtr network = make_q_network(spec);
  network->eval();
  const torch::Tensor states = torch::rand({2, spec.input_channels(), 32, 32});
  const auto [q, aux] = network->forward_with_aux(states);
  EXPECT_EQ(q.sizes(), (std::vector<std::int64_t>{2, 11}));
  EXPECT_EQ(aux.sizes(), (std::vector<std::int64_t>{2, 3}));
  EXPECT_TRUE(torch::allclose(q, network->forward(states)));
  EXPECT_THROW(make_q_network(plain)->forward_with_aux(states), std::logic_error);
}

TEST(QNetwork, StatesAreScaledFromStoredBytes) {
  NetworkSpec spec = spec_of(QNetKind::ConvNet, QInput::Rgbd, 32);
  std::vector<std::uint8_t> bytes(2 * spec.state_bytes(), 0);
  bytes[0] = 255;                       // first pixel of channel 0 of state 0
  bytes[spec.state_bytes() + 5] = 51;   // sixth pixel of channel 0 of state 1
  const torch::Tensor x = states_to_tensor(bytes.data(), 2, spec);
  EXPECT_EQ(x.sizes().vec(), (std::vector<std::int64_t>{2, 16, 32, 32}));
  EXPECT_FLOAT_EQ(x[0][0][0][0].item<float>(), 1.0f);
  EXPECT_FLOAT_EQ(x[1][0][0][5].item<float>(), 0.2f);
  EXPECT_FLOAT_EQ(x.sum().item<float>(), 1.2f);
}

}  // namespace
}  // namespace avt
