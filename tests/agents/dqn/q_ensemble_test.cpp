// dqn:A+B+...: the mean of the members' Q values, members that must read the same frames and
// agree on their training scene, and the shipped model averaged with itself acting as itself.
#include "agents/dqn/q_ensemble.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "agents/dqn/checkpoint_file.h"
#include "agents/registry.h"
#include "engine/env/environment.h"
#include "engine/io/input_error.h"
#include "engine/io/target_library.h"
#include "engine/scene/scene_json.h"
#include "tests/agents/agent_loop.h"
#include "tests/agents/dqn/model_test_files.h"

namespace avt {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) { return testing::scratch_file("avt_q_ensemble_test", name); }

NetworkSpec small_spec() {
  NetworkSpec spec;
  spec.resolution_px = 32;
  return spec;
}

// A freshly initialised network saved as a model file: different seeds give different values.
fs::path saved_model(const std::string& name, const NetworkSpec& spec, std::uint64_t seed) {
  const fs::path file = scratch(name);
  QModel(spec, seed).save(file, {{"test", name}});
  return file;
}

std::vector<std::uint8_t> random_state(const NetworkSpec& spec, std::uint64_t seed) {
  return testing::random_states(spec, 1, seed);
}

// Rewrites the file's header "trained_for", as avt train writes it from its scene.
void declare_trained_for(const fs::path& file, const nlohmann::json& trained_for) {
  CheckpointFile contents = read_checkpoint_file(file);
  contents.header["trained_for"] = trained_for;
  write_checkpoint_file(file, contents);
}

TEST(QEnsemble, ActsOnTheMeanOfItsMembersValues) {
  const NetworkSpec spec = small_spec();
  const fs::path a = saved_model("mean_a.avtdqn", spec, 1), b = saved_model("mean_b.avtdqn", spec, 2),
                 c = saved_model("mean_c.avtdqn", spec, 3);
  const std::vector<std::uint8_t> state = random_state(spec, 7);
  const std::vector<float> qa = QModel::load(a)->q_values(state.data()), qb = QModel::load(b)->q_values(state.data()),
                           qc = QModel::load(c)->q_values(state.data());
  ASSERT_NE(qa, qb) << "the members must differ for the mean to say anything";

  const std::vector<float> mean = QEnsemble({a, b, c}).q_values(state.data());
  ASSERT_EQ(mean.size(), 11u);
  for (int action = 0; action < 11; ++action)
    EXPECT_NEAR(mean[action], (qa[action] + qb[action] + qc[action]) / 3, 1e-6) << "action " << action;
  // One member is exactly that member.
  EXPECT_EQ(QEnsemble({a}).q_values(state.data()), qa);
}

TEST(QEnsemble, TheAgentSpecSplitsAtPlusAndRefusesAnEmptyMember) {
  EXPECT_EQ(QEnsemble::member_files_of("a.avtdqn+dir/b.avtdqn+c"),
            (std::vector<fs::path>{"a.avtdqn", "dir/b.avtdqn", "c"}));
  EXPECT_EQ(QEnsemble::member_files_of("only.avtdqn"), std::vector<fs::path>{"only.avtdqn"});
  for (const std::string spec : {"a++b", "a+", "+a", ""}) {
    try {
      QEnsemble::member_files_of(spec);
      ADD_FAILURE() << "accepted \"" << spec << "\"";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "--agent") << spec;
    }
  }
}

// Writes `text` as an ensemble file in the scratch folder.
fs::path ensemble_file(const std::string& name, const std::string& text) {
  const fs::path file = scratch(name);
  std::ofstream(file) << text;
  return file;
}

TEST(QEnsemble, AnEnsembleFileListsMembersRelativeToItsFolder) {
  const NetworkSpec spec = small_spec();
  const fs::path a = saved_model("file_a.avtdqn", spec, 1), b = saved_model("file_b.avtdqn", spec, 2);
  const fs::path file = ensemble_file("pair.json", R"({"about": "a test pair", "members": ["file_a.avtdqn", "file_b.avtdqn"]})");
  EXPECT_EQ(QEnsemble::member_files_of(file.string()), (std::vector<fs::path>{a, b}));
  const std::vector<std::uint8_t> state = random_state(spec, 5);
  EXPECT_EQ(QEnsemble(QEnsemble::member_files_of(file.string())).q_values(state.data()),
            QEnsemble({a, b}).q_values(state.data()));

  // Malformed files name themselves and the field.
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"about": "nothing"})", "$.members"},
      {R"({"members": []})", "$.members"},
      {R"({"members": ["file_a.avtdqn", 3]})", "$.members[1]"},
      {R"({"members": ["pair.json"]})", "$.members[0]"},
      {R"({"members": ["file_a.avtdqn"], "weights": [1]})", "$.weights"}};
  for (const auto& [text, field] : cases) {
    const fs::path bad = ensemble_file("bad.json", text);
    try {
      QEnsemble::member_files_of(bad.string());
      ADD_FAILURE() << "accepted " << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), bad.string()) << text;
      EXPECT_EQ(e.field(), field) << text;
    }
  }
  EXPECT_THROW(QEnsemble::member_files_of(scratch("missing.json").string()), InputError);
}

TEST(QEnsemble, RefusesAMemberThatReadsOtherFramesNamingItsFileAndField) {
  const NetworkSpec spec = small_spec();
  const fs::path first = saved_model("input_first.avtdqn", spec, 1);
  NetworkSpec other_history = spec;
  other_history.history = 2;
  NetworkSpec colour = spec;
  colour.input = QInput::Color;
  NetworkSpec other_side = spec;
  other_side.resolution_px = 48;
  const std::vector<std::pair<NetworkSpec, std::string>> cases = {
      {other_history, "network.history"}, {colour, "network.input"}, {other_side, "network.resolution_px"}};
  for (const auto& [member_spec, field] : cases) {
    const fs::path member = saved_model("input_member.avtdqn", member_spec, 2);
    try {
      QEnsemble({first, member});
      ADD_FAILURE() << "accepted a member differing in " << field;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), member.string());
      EXPECT_EQ(e.field(), field);
    }
  }
  // A different architecture reading the same frames is a valid member.
  NetworkSpec dueling = spec;
  dueling.dueling = true;
  EXPECT_EQ(QEnsemble({first, saved_model("input_dueling.avtdqn", dueling, 3)}).size(), 2);
}

TEST(QEnsemble, MembersMustNotContradictEachOthersTrainingScene) {
  const NetworkSpec spec = small_spec();
  const fs::path position = saved_model("scene_position.avtdqn", spec, 1);
  const fs::path force = saved_model("scene_force.avtdqn", spec, 2);
  const fs::path undeclared = saved_model("scene_undeclared.avtdqn", spec, 3);
  declare_trained_for(position, {{"actuator", "position"}, {"action_scale", 0.5}});
  declare_trained_for(force, {{"actuator", "force"}, {"action_scale", 50.0}});
  try {
    QEnsemble({position, force});
    ADD_FAILURE() << "averaged a position model with a force model";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), force.string());
    // Both its actuator and its bound contradict; the first field found is named.
    EXPECT_TRUE(e.field() == "trained_for.actuator" || e.field() == "trained_for.action_scale") << e.field();
  }
  // A member that declares nothing adds nothing; the ensemble keeps what the others declare,
  // in either order.
  for (const std::vector<fs::path>& members : {std::vector<fs::path>{undeclared, position},
                                               std::vector<fs::path>{position, undeclared}}) {
    const QEnsemble ensemble(members);
    ASSERT_TRUE(ensemble.trained_for().actuator);
    EXPECT_EQ(*ensemble.trained_for().actuator, ActuatorMode::Position);
    EXPECT_EQ(ensemble.trained_for().action_scale.value_or(0), 0.5);
    EXPECT_EQ(ensemble.trained_for().depth_far_m.value_or(0), spec.depth_far_m);
    EXPECT_NE(ensemble.trained_for().declared_by.find(position.string()), std::string::npos);
  }
}

TEST(QEnsemble, TheShippedModelAveragedWithItselfFliesTheShippedModelsTrajectory) {
  // (q + q) / 2 == q exactly in floating point, so every action and therefore every state of
  // the episode must match the single model's.
  const std::string shipped = std::string(AVT_SOURCE_DIR) + "/assets/models/convnet_rgbd.avtdqn";
  SceneSpec scene = load_scene(std::string(AVT_SOURCE_DIR) + "/scenes/experiments/base.json");
  scene.chaser.actuator = ActuatorMode::Position;
  scene.targets.resize(1);
  scene.targets[0].model = TargetLibrary::shipped().split("train").front().name;
  scene.targets[0].mesh_path.clear();
  const auto trajectory = [&](const std::string& agent_spec) {
    const std::unique_ptr<Agent> agent = make_agent(agent_spec);
    Environment env(scene);
    std::vector<double> errors_m;
    testing::run_agent(env, *agent, 3, 60, [&](const StepResult& r) {
      errors_m.push_back(r.info.error_m);
      return true;
    });
    return std::make_pair(agent->name(), errors_m);
  };
  const auto [single_name, single] = trajectory("dqn:" + shipped);
  const auto [pair_name, pair] = trajectory("dqn:" + shipped + "+" + shipped);
  EXPECT_EQ(single_name, "dqn-convnet-rgbd");
  EXPECT_EQ(pair_name, "dqn-convnet-rgbd-x2");
  ASSERT_EQ(single.size(), 60u);
  EXPECT_EQ(pair, single);
}

}  // namespace
}  // namespace avt
