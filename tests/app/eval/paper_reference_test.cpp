// Which of the paper's rows each evaluation is set beside.
#include "app/eval/paper_reference.h"

#include <gtest/gtest.h>

namespace avt {
namespace {

TEST(PaperReference, BaselinesAreFoundBySpec) {
  const auto kcf = paper_reference("pbvs:kcf", "pbvs-kcf", "force", "none");
  ASSERT_TRUE(kcf);
  EXPECT_DOUBLE_EQ(kcf->ael, 366.58);
  // Other trackers stand beside SiamRPN, the nearest published PBVS; Table 3 is SiamRPN only.
  EXPECT_DOUBLE_EQ(paper_reference("pbvs:csrt", "pbvs-csrt", "velocity", "none")->aer, 2790.78);
  EXPECT_DOUBLE_EQ(paper_reference("pbvs:kcf", "pbvs-kcf", "force", "delay")->ael, 423.67);
  EXPECT_FALSE(paper_reference("oracle", "oracle (upper bound)", "force", "none"));
  EXPECT_FALSE(paper_reference("random", "random", "force", "noise"));
}

TEST(PaperReference, TrainedNetworksAreFoundByTheirName) {
  // The spec is a path; the agent's name says which network it is.
  const std::string spec = "dqn:assets/models/convnet_rgbd.avtdqn";
  EXPECT_DOUBLE_EQ(paper_reference(spec, "dqn-convnet-rgbd", "position", "none")->aer, 381.74);
  EXPECT_DOUBLE_EQ(paper_reference(spec, "dqn-convnet-color", "position", "none")->ael, 963.52);
  EXPECT_DOUBLE_EQ(paper_reference(spec, "dqn-convnet-rgbd", "position", "blur4")->aer, -37.66);
  EXPECT_DOUBLE_EQ(paper_reference(spec, "dqn-convnet-rgbd", "position", "noise+delay+blur3")->ael, 983.50);
  EXPECT_FALSE(paper_reference(spec, "dqn-convnet-color", "position", "blur1"));
  EXPECT_FALSE(paper_reference(spec, "dqn-resnet18-rgbd", "position", "none"));
  // An ensemble of ConvNet RGB-D networks stands beside the same DRLAVT rows.
  EXPECT_DOUBLE_EQ(paper_reference(spec, "dqn-convnet-rgbd-x3", "position", "none")->aer, 381.74);
  EXPECT_DOUBLE_EQ(paper_reference(spec, "dqn-convnet-rgbd-x2", "position", "blur4")->aer, -37.66);
  EXPECT_FALSE(paper_reference(spec, "dqn-resnet18-rgbd-x2", "position", "none"));
}

}  // namespace
}  // namespace avt
