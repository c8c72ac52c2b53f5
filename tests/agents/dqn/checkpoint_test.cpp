// Model files and training checkpoints: exact round trips, and every bad file an InputError
// that names the file (the CLI turns it into exit code 2).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "agents/dqn/checkpoint_file.h"
#include "agents/dqn/dqn_learner.h"
#include "agents/dqn/q_model.h"
#include "agents/dqn/q_network.h"
#include "engine/io/input_error.h"
#include "tests/agents/dqn/model_test_files.h"

namespace avt {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) { return testing::scratch_file("avt_checkpoint_test", name); }

using testing::random_states;

NetworkSpec small_spec(QNetKind net = QNetKind::ConvNet) {
  NetworkSpec spec;
  spec.net = net;
  spec.resolution_px = 32;
  return spec;
}

// Loading `file` must fail with an InputError whose message names the file and says `why`.
void expect_rejected(const fs::path& file, const std::string& why) {
  try {
    QModel::load(file);
    ADD_FAILURE() << "loaded " << file;
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(file.string()), std::string::npos) << message;
    EXPECT_NE(message.find(why), std::string::npos) << message;
  }
}

TEST(Checkpoint, SaveThenLoadGivesIdenticalQValues) {
  for (QNetKind net : {QNetKind::ConvNet, QNetKind::ResNet18}) {
    const NetworkSpec spec = small_spec(net);
    const QModel model(spec, 42);
    const fs::path file = scratch(std::string(to_string(net)) + ".avtdqn");
    model.save(file, {{"note", "test"}});
    const std::unique_ptr<QModel> loaded = QModel::load(file);
    EXPECT_EQ(loaded->spec().net, net);
    const std::vector<std::uint8_t> states = random_states(spec, 3, 1);
    EXPECT_EQ(model.q_values(states.data(), 3), loaded->q_values(states.data(), 3)) << to_string(net);
  }
}

TEST(Checkpoint, TrainingCheckpointRestoresNetworksAndOptimizer) {
  NetworkSpec spec = small_spec();
  spec.dropout = 0;  // so two learners given the same batches take the same steps
  ReplayBatch batch;
  batch.size = 2;
  batch.states = random_states(spec, 2, 3);
  batch.next_states = random_states(spec, 2, 4);
  batch.actions = {1, 5};
  batch.rewards = {0.5f, -1.0f};
  batch.terminal = {0, 0};
  DqnLearner a(spec, LearnerConfig{}, 7);
  for (int i = 0; i < 3; ++i) a.update(batch);
  const fs::path file = scratch("training.avtdqn");
  a.save_checkpoint(file, {{"episode", 12}});
  DqnLearner b(spec, LearnerConfig{}, 8);  // other initial weights, overwritten by the load
  EXPECT_EQ(b.load_checkpoint(file).at("episode"), 12);
  // Same weights, same target network, same Adam moments: the next step is identical.
  a.update(batch);
  b.update(batch);
  EXPECT_EQ(a.q_values(batch.states.data(), 2), b.q_values(batch.states.data(), 2));
  // A model file is not a training checkpoint, and vice versa a checkpoint is a model.
  a.save_model(scratch("model.avtdqn"), {});
  EXPECT_THROW(b.load_checkpoint(scratch("model.avtdqn")), InputError);
  EXPECT_NO_THROW(QModel::load(file));
}

TEST(Checkpoint, CorruptOrForeignFilesAreInputErrorsNamingTheFile) {
  const fs::path good = scratch("good.avtdqn");
  QModel(small_spec(), 1).save(good, {});
  std::string bytes;
  {
    std::ifstream in(good, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const auto write = [](const fs::path& path, const std::string& contents) {
    std::ofstream(path, std::ios::binary) << contents;
    return path;
  };
  std::string flipped = bytes;
  flipped[flipped.size() / 2] ^= 0x40;
  expect_rejected(write(scratch("flipped.avtdqn"), flipped), "checksum");
  expect_rejected(write(scratch("truncated.avtdqn"), bytes.substr(0, bytes.size() / 3)), "checksum");
  expect_rejected(write(scratch("empty.avtdqn"), ""), "not a DQN checkpoint");
  expect_rejected(write(scratch("text.avtdqn"), "{\"not\": \"a model\"}\n"), "not a DQN checkpoint");
  expect_rejected(scratch("missing.avtdqn"), "cannot open");
  expect_rejected(fs::temp_directory_path(), "is a folder");
}

TEST(Checkpoint, WrongShapedWeightsAreAnInputErrorNamingTheTensor) {
  // A header that promises a 64 px ConvNet around the weights of a 32 px one.
  const NetworkSpec small = small_spec();
  NetworkSpec large = small;
  large.resolution_px = 64;
  CheckpointFile file;
  file.header = {{"kind", "model"}, {"network", to_json(large)}};
  file.sections["online"] = serialize_network(make_q_network(small));
  const fs::path path = scratch("wrong_shape.avtdqn");
  write_checkpoint_file(path, file);
  expect_rejected(path, "fc1.weight");
  // Weights of another architecture altogether.
  file.sections["online"] = serialize_network(make_q_network(small_spec(QNetKind::ResNet18)));
  write_checkpoint_file(path, file);
  expect_rejected(path, "cannot read the network weights");
  // A header outside the ranges any network is built for.
  file.header["network"]["resolution_px"] = 4;
  write_checkpoint_file(path, file);
  expect_rejected(path, "resolution_px");
}

}  // namespace
}  // namespace avt
