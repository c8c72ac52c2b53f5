// The simulation thread: it answers commands with snapshots while the caller never waits for
// its work, paces steps in real time, and the handover buffers never share images.
#include "app/studio/sim/sim_thread.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "app/studio/sim/latest_value.h"
#include "app/studio/sim/step_pacer.h"
#include "engine/io/input_error.h"
#include "tests/engine/test_scenes.h"

namespace avt {
namespace {

using Clock = std::chrono::steady_clock;

// Polls for a snapshot that has applied every command sent (up to 20 s).
SimSnapshot wait_for_commands(SimThread& sim) {
  SimSnapshot s;
  const auto deadline = Clock::now() + std::chrono::seconds(20);
  while (Clock::now() < deadline) {
    if (sim.take_latest(s) && s.commands_applied >= sim.commands_sent()) return s;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ADD_FAILURE() << "no snapshot answered the commands";
  return s;
}

TEST(StepPacer, OwesOneStepPerControlPeriodAtRealTime) {
  StepPacer pacer(0.1);
  EXPECT_EQ(pacer.due(0.05), 0);
  EXPECT_EQ(pacer.due(0.05), 1);
  pacer.set_speed(4);
  EXPECT_EQ(pacer.due(0.1), 4);
  pacer.set_speed(0.25);
  EXPECT_EQ(pacer.due(0.3), 0);
  EXPECT_EQ(pacer.due(0.1), 1);
}

TEST(StepPacer, AStallIsNotRepaidWithABurst) {
  StepPacer pacer(0.1);
  EXPECT_LE(pacer.due(10.0), 4);
}

TEST(LatestValue, ReaderGetsOnlyTheNewestAndBuffersCirculate) {
  LatestValue<cv::Mat> exchange;
  cv::Mat back(2, 2, CV_8UC1, cv::Scalar(1)), front;
  const uchar* first_buffer = back.data;
  exchange.publish(back);
  EXPECT_TRUE(back.empty());  // the writer got the (empty) slot back to fill next
  back = cv::Mat(2, 2, CV_8UC1, cv::Scalar(2));
  exchange.publish(back);     // replaces the untaken value
  ASSERT_TRUE(exchange.take(front));
  EXPECT_EQ(front.at<uchar>(0, 0), 2);
  EXPECT_FALSE(exchange.take(front));
  EXPECT_EQ(back.data, first_buffer);  // the older value's buffer went back to the writer
}

TEST(SimThread, AnswersCommandsWithSnapshots) {
  SimThread sim(testing::box_scene(), "manual", 3);
  sim.send(sim::Step{});
  sim.send(sim::Step{});
  const SimSnapshot s = wait_for_commands(sim);
  EXPECT_EQ(s.step, 2);
  EXPECT_EQ(s.seed, 3u);
  EXPECT_FALSE(s.camera_rgb.empty());
}

// Checked against the clock it ran by, not against a sleep: however slow the machine, a
// playing simulation advances, and at x1 it is never ahead of real time.
TEST(SimThread, PlaysInRealTimeWithoutTheCallerWaiting) {
  SimThread sim(testing::box_scene(), "idle", 1);
  const auto t0 = Clock::now();
  sim.send(sim::Play{true});
  SimSnapshot s;
  const auto deadline = t0 + std::chrono::seconds(60);
  while (Clock::now() < deadline && !(sim.take_latest(s) && s.step >= 3))
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  const double elapsed_s = std::chrono::duration<double>(Clock::now() - t0).count();
  sim.send(sim::Play{false});
  EXPECT_GE(s.step, 3) << "the playing simulation never advanced";
  // One step is due per 0.1 s control period: at most elapsed / 0.1 of them, plus the one due now.
  EXPECT_LE(s.step, elapsed_s / 0.1 + 1) << "ahead of real time after " << elapsed_s << " s";
}

TEST(SimThread, RefusedFirstSceneIsReportedToTheCaller) {
  SceneSpec broken = testing::box_scene();
  broken.targets[0].mesh_path = "missing.obj";
  EXPECT_THROW(SimThread(broken, "manual", 1), InputError);
}

}  // namespace
}  // namespace avt
