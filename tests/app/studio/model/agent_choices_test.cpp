// The agent panel's choices come from the registry's own list, so new agents (DQN) appear.
#include "app/studio/model/agent_choices.h"

#include <gtest/gtest.h>

#include "agents/registry.h"

namespace avt {
namespace {

TEST(AgentChoices, OffersEveryRegistrySpecAndMarksThoseTakingAnArgument) {
  const std::vector<AgentChoice> choices =
      agent_choices("idle, random, script:FILE, manual, pbvs:kcf, dqn:CHECKPOINT, oracle (upper bound: reads ground truth)");
  ASSERT_EQ(choices.size(), 7u);
  EXPECT_EQ(choices[2].spec, "script:");
  EXPECT_EQ(choices[2].argument, "FILE");
  EXPECT_EQ(choices[4].spec, "pbvs:kcf");
  EXPECT_TRUE(choices[4].argument.empty());
  EXPECT_EQ(choices[5].spec, "dqn:");
  EXPECT_EQ(choices[5].argument, "CHECKPOINT");
  EXPECT_EQ(choices[6].spec, "oracle");
  EXPECT_EQ(choices[6].label, "oracle (upper bound: reads ground truth)");
}

TEST(AgentChoices, EveryArgumentFreeChoiceIsAcceptedByTheRegistry) {
  for (const AgentChoice& choice : agent_choices(agent_specs_help())) {
    if (choice.argument.empty()) {
      EXPECT_NO_THROW(make_agent(choice.spec)) << choice.spec;
    }
  }
}

}  // namespace
}  // namespace avt
