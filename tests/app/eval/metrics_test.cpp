#include "app/eval/metrics.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/eval/evaluation.h"
#include "app/eval/perturbation_list.h"
#include "app/eval/results_csv.h"
#include "engine/env/episode_seeds.h"
#include "engine/io/input_error.h"

namespace avt {
namespace {

std::vector<EpisodeRow> fixed_rows() {
  return {{"a", 0, 1, 100, -50.0, 200, 1000, true, false, 0},
          {"a", 1, 2, 300, 150.0, 400, 1200, true, false, 2},
          {"b", 0, 3, 1000, 600.0, 300, 800, false, true, 0},
          {"b", 1, 4, 600, 100.0, 100, 1000, true, false, 1}};
}

TEST(Metrics, AelAndAerAreMeansOverEpisodes) {
  const Aggregate a = aggregate(fixed_rows());
  EXPECT_EQ(a.episodes, 4);
  EXPECT_DOUBLE_EQ(a.ael, (100 + 300 + 1000 + 600) / 4.0);
  EXPECT_DOUBLE_EQ(a.aer, (-50 + 150 + 600 + 100) / 4.0);
  // Speeds weight every decision alike: 2000 decisions in 0.5 + 0.75 + 10/3 + 6 s, 2000 steps
  // in 0.1 + 0.25 + 1.25 + 0.6 s.
  EXPECT_NEAR(a.decisions_per_s, 2000.0 / (0.5 + 0.75 + 10.0 / 3.0 + 6.0), 1e-9);
  EXPECT_NEAR(a.env_steps_per_s, 2000.0 / 2.2, 1e-9);
  EXPECT_DOUBLE_EQ(a.truncated_share, 0.25);
  // Population std of {100, 300, 1000, 600} around 500.
  EXPECT_NEAR(a.ael_std, std::sqrt((160000 + 40000 + 250000 + 10000) / 4.0), 1e-9);
}

TEST(Metrics, PerTargetGroupsByName) {
  const auto by_target = aggregate_by_target(fixed_rows());
  ASSERT_EQ(by_target.size(), 2u);
  EXPECT_DOUBLE_EQ(by_target.at("a").ael, 200.0);
  EXPECT_DOUBLE_EQ(by_target.at("b").aer, 350.0);
}

TEST(Metrics, EmptyRowsGiveZeros) {
  const Aggregate a = aggregate({});
  EXPECT_EQ(a.episodes, 0);
  EXPECT_EQ(a.ael, 0);
}

TEST(Protocol, ResultsCsvReadsBackItsRows) {
  const std::filesystem::path csv = std::filesystem::temp_directory_path() / "avt_metrics_results.csv";
  std::ofstream(csv) << "target,repeat,seed,length,return,decisions_per_s,env_steps_per_s,terminated,truncated,"
                        "collisions\nrocket_03,1,2001,1000,-12.5,612.25,1400,0,1,3\n";
  const std::vector<EpisodeRow> rows = read_results_csv(csv);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].target, "rocket_03");
  EXPECT_EQ(rows[0].seed, 2001u);
  EXPECT_EQ(rows[0].length, 1000);
  EXPECT_DOUBLE_EQ(rows[0].episode_return, -12.5);
  EXPECT_DOUBLE_EQ(rows[0].decisions_per_s, 612.25);
  EXPECT_TRUE(rows[0].truncated);
  EXPECT_FALSE(rows[0].terminated);
  EXPECT_EQ(rows[0].collisions, 3);
  // Rows written since the action statistics carry 33 counts: approach, tracking, lost x 11.
  std::string counts;
  for (int k = 0; k < 33; ++k) counts += "," + std::to_string(k == 11 + 5 ? 7 : 0);
  std::ofstream(csv) << "header\nrocket_03,1,2001,1000,-12.5,612.25,1400,0,1,3" << counts << "\n";
  EXPECT_EQ(read_results_csv(csv)[0].action_counts[1][5], 7);  // tracking, action 5
  // A short or non-numeric line names the file and the line.
  std::ofstream(csv) << "header\nrocket_03,1,x,1000,-12.5,612.25,1400,0,1,3\n";
  try {
    read_results_csv(csv);
    ADD_FAILURE() << "a corrupt results.csv was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
}

TEST(Protocol, ResultsCsvCarriesDeltaVAndPropellantAndReadsOlderFilesWithout) {
  const std::filesystem::path csv = std::filesystem::temp_directory_path() / "avt_metrics_fuel.csv";
  EpisodeRow row;
  row.target = "rocket_03";
  row.delta_v_mps = 4.25;
  row.propellant_kg = 0.2236;
  row.fuel_known = true;
  write_results_csv({row}, csv);
  const std::vector<EpisodeRow> back = read_results_csv(csv);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_TRUE(back[0].fuel_known);
  EXPECT_DOUBLE_EQ(back[0].delta_v_mps, 4.25);
  EXPECT_DOUBLE_EQ(back[0].propellant_kg, 0.2236);
  // The aggregate has the means only when every row knows them.
  EXPECT_TRUE(aggregate(back).fuel_known);
  EXPECT_DOUBLE_EQ(aggregate({row, row}).delta_v_mps, 4.25);
  // A file written before the fuel columns (10 + 33 cells) reads with the fuel unknown.
  std::string counts;
  for (int k = 0; k < 33; ++k) counts += ",0";
  std::ofstream(csv) << "header\nrocket_03,1,2001,1000,-12.5,612.25,1400,0,1,3" << counts << "\n";
  const std::vector<EpisodeRow> old = read_results_csv(csv);
  EXPECT_FALSE(old[0].fuel_known);
  EXPECT_FALSE(aggregate({old[0], row}).fuel_known);
  std::filesystem::remove(csv);
}

TEST(Protocol, ResultsCsvCarriesThePointingErrorAndReadsOlderFilesWithout) {
  const std::filesystem::path csv = std::filesystem::temp_directory_path() / "avt_metrics_pointing.csv";
  EpisodeRow row;
  row.target = "rocket_03";
  row.fuel_known = true;
  row.pointing_error_deg = 3.5;
  row.pointing_known = true;
  EpisodeRow other = row;
  other.pointing_error_deg = 1.5;
  write_results_csv({row, other}, csv);
  const std::vector<EpisodeRow> back = read_results_csv(csv);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_TRUE(back[0].pointing_known);
  EXPECT_DOUBLE_EQ(back[0].pointing_error_deg, 3.5);
  EXPECT_DOUBLE_EQ(aggregate(back).pointing_error_deg, 2.5);  // the mean of the episodes' means
  EXPECT_TRUE(aggregate(back).pointing_known);
  // A file of the fuel issue (10 + 33 + 2 cells) reads with the fuel known, the pointing not.
  std::string counts;
  for (int k = 0; k < 33; ++k) counts += ",0";
  std::ofstream(csv) << "header\nrocket_03,1,2001,1000,-12.5,612.25,1400,0,1,3" << counts << ",4.25,0.2\n";
  const std::vector<EpisodeRow> old = read_results_csv(csv);
  EXPECT_TRUE(old[0].fuel_known);
  EXPECT_FALSE(old[0].pointing_known);
  EXPECT_FALSE(aggregate({old[0], row}).pointing_known);
  std::filesystem::remove(csv);
}

TEST(Protocol, PerturbationListsParseAndRoundTrip) {
  const SceneSpec all = with_perturbations("noise,delay,blur3", SceneSpec{});
  EXPECT_TRUE(all.perturbations.actuator_noise);
  EXPECT_TRUE(all.perturbations.time_delay);
  EXPECT_EQ(all.perturbations.blur_level, 3);
  EXPECT_FALSE(all.sensors.camera.enabled);
  EXPECT_FALSE(all.sensors.depth.enabled);
  EXPECT_EQ(describe_perturbations(all), "noise+delay+blur3");
  EXPECT_EQ(describe_perturbations(with_perturbations("none", SceneSpec{})), "none");
  EXPECT_THROW(with_perturbations("blur5", SceneSpec{}), InputError);
  EXPECT_THROW(with_perturbations("wind", SceneSpec{}), InputError);
}

TEST(Protocol, SensorPerturbationsKeepTheScenesValues) {
  // camera_noise and depth_model switch the models on with whatever the scene says.
  SceneSpec scene;
  scene.sensors.camera.read_noise_levels = 7;
  scene.sensors.depth.max_range_m = 9;
  const SceneSpec sensed = with_perturbations("camera_noise,depth_model", scene);
  EXPECT_TRUE(sensed.sensors.camera.enabled);
  EXPECT_TRUE(sensed.sensors.depth.enabled);
  EXPECT_EQ(sensed.sensors.camera.read_noise_levels, 7);
  EXPECT_EQ(sensed.sensors.depth.max_range_m, 9);
  EXPECT_EQ(describe_perturbations(sensed), "camera_noise+depth_model");
  EXPECT_EQ(describe_perturbations(with_perturbations("blur1,depth_model", SceneSpec{})), "blur1+depth_model");
  EXPECT_NE(perturbation_names().find("camera_noise, depth_model"), std::string::npos);
}

}  // namespace
}  // namespace avt
