#include "agents/registry.h"

#include <gtest/gtest.h>

#include "engine/io/input_error.h"

namespace avt {
namespace {

// Every spec make_agent accepts, as help texts and error messages must list them.
constexpr const char* kValidSpecs[] = {"idle",      "random",     "script:FILE", "manual", "pbvs:kcf",
                                       "pbvs:csrt", "pbvs:mosse", "pbvs:mil",    "oracle"};

TEST(Registry, MakesEveryListedAgent) {
  const std::pair<std::string, std::string> specs[] = {{"idle", "idle"},           {"random", "random"},
                                                       {"manual", "manual"},       {"pbvs:kcf", "pbvs-kcf"},
                                                       {"pbvs:csrt", "pbvs-csrt"}, {"pbvs:mosse", "pbvs-mosse"},
                                                       {"pbvs:mil", "pbvs-mil"},   {"oracle", "oracle (upper bound)"}};
  for (const auto& [spec, name] : specs) {
    const std::unique_ptr<Agent> agent = make_agent(spec);
    ASSERT_TRUE(agent) << spec;
    EXPECT_EQ(agent->name(), name);
  }
}

TEST(Registry, OnlyTheOracleAsksForGroundTruth) {
  for (const char* spec : {"idle", "random", "manual", "pbvs:kcf", "pbvs:csrt", "pbvs:mosse", "pbvs:mil"})
    EXPECT_FALSE(make_agent(spec)->needs_ground_truth()) << spec;
  EXPECT_TRUE(make_agent("oracle")->needs_ground_truth());
}

TEST(Registry, ScriptSpecReadsItsFile) {
  EXPECT_EQ(make_agent("script:" + std::string(AVT_SOURCE_DIR) + "/tests/testdata/cli/script_forward.json")->name(),
            "script");
  EXPECT_THROW(make_agent("script:/nonexistent/actions.json"), InputError);
}

TEST(Registry, UnknownSpecIsAnInputErrorListingTheValidOnes) {
  for (const char* spec : {"", "pbvs", "pbvs:", "pbvs:siamrpn", "PBVS:kcf", "orcale", "manual:keys", "dqn"}) {
    try {
      make_agent(spec);
      ADD_FAILURE() << "accepted \"" << spec << "\"";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_EQ(e.field(), "--agent");
      for (const char* valid : kValidSpecs)
        EXPECT_NE(message.find(valid), std::string::npos) << valid << " missing from: " << message;
    }
  }
}

TEST(Registry, HelpListsEverySpec) {
  const std::string help = agent_specs_help();
  for (const char* valid : kValidSpecs) EXPECT_NE(help.find(valid), std::string::npos) << valid;
}

}  // namespace
}  // namespace avt
