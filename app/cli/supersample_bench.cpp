#include "app/cli/supersample_bench.h"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <memory>
#include <string>
#include <vector>

#include "app/cli/bench_clock.h"
#include "engine/env/action_set.h"
#include "engine/env/environment.h"
#include "engine/image/cv_image.h"

namespace avt {

namespace {

constexpr int kCompareRounds = 3;            // interleaved rounds; the median is reported
constexpr int kReferencePx = 256;     // the paper's camera, which the shipped DQN was trained on
const int kSupersamples[] = {1, 2, 4};

struct FrameVariant {
  std::string name;
  int camera_px = 0;    // px, the camera's width and height
  int supersample = 1;  // camera.supersample
};

// The frame the network reads: the observation, area-averaged to `side` when it is larger.
void network_frame(const Observation& obs, int side, cv::Mat& rgb, cv::Mat& depth) {
  if (obs.rgb.width_px() == side) {
    rgb = cv_view(obs.rgb);
    depth = cv_view(obs.depth_m);
    return;
  }
  cv::resize(cv_view(obs.rgb), rgb, cv::Size(side, side), 0, 0, cv::INTER_AREA);
  cv::resize(cv_view(obs.depth_m), depth, cv::Size(side, side), 0, 0, cv::INTER_AREA);
}

SceneSpec variant_scene(const SceneSpec& base, const FrameVariant& v) {
  SceneSpec scene = base;
  scene.camera.width_px = scene.camera.height_px = v.camera_px;
  scene.camera.supersample = v.supersample;
  return scene;
}

// Steps/s and CPU per step of one variant, its network frame made every step.
BenchRate variant_rate(const SceneSpec& scene, int side, int steps, int warmup) {
  Environment env(scene);
  env.reset(1);
  const ChaserCommand idle = command_from_action(0, scene.chaser);
  cv::Mat rgb, depth;
  for (int i = 0; i < warmup; ++i) network_frame(env.step(idle).observation, side, rgb, depth);
  const BenchClock start;
  for (int i = 0; i < steps; ++i) network_frame(env.step(idle).observation, side, rgb, depth);
  return BenchRate(start, steps);
}

// Mean absolute differences to the reference over `steps` steps of one trajectory, all
// variants stepped in lockstep from the same seed.
std::vector<std::pair<double, double>> differences(const SceneSpec& base, const std::vector<FrameVariant>& variants,
                                                   int side, int steps) {
  std::vector<std::unique_ptr<Environment>> envs;
  for (const FrameVariant& v : variants) envs.push_back(std::make_unique<Environment>(variant_scene(base, v)));
  std::vector<std::pair<double, double>> sums(variants.size(), {0.0, 0.0});
  const ChaserCommand idle = command_from_action(0, base.chaser);
  for (int step = 0; step < steps; ++step) {
    std::vector<cv::Mat> rgb(envs.size()), depth(envs.size());
    for (std::size_t i = 0; i < envs.size(); ++i) {
      const StepResult& r = step == 0 ? envs[i]->reset(1) : envs[i]->step(idle);
      network_frame(r.observation, side, rgb[i], depth[i]);
    }
    for (std::size_t i = 0; i < envs.size(); ++i) {
      sums[i].first += cv::norm(rgb[i], rgb[0], cv::NORM_L1) / static_cast<double>(rgb[0].total() * 3);
      sums[i].second += cv::norm(depth[i], depth[0], cv::NORM_L1) / static_cast<double>(depth[0].total());
    }
  }
  for (auto& s : sums) s = {s.first / steps, s.second / steps};
  return sums;
}

}  // namespace

int bench_supersample(const BenchOptions& o) {
  const SceneSpec base = bench_scene("satellite_03");
  const int side = o.resolution > 0 ? o.resolution : 64;  // the shipped DQN reads 64 px
  std::vector<FrameVariant> variants = {{std::to_string(kReferencePx) + " + resize", kReferencePx, 1}};
  for (int f : kSupersamples) variants.push_back({"native x" + std::to_string(f), side, f});
  std::vector<std::vector<double>> rates(variants.size()), cpus(variants.size());
  // Interleaved, so a load change on the shared machine hits every variant alike.
  for (int round = 0; round < kCompareRounds; ++round)
    for (std::size_t i = 0; i < variants.size(); ++i) {
      const BenchRate r = variant_rate(variant_scene(base, variants[i]), side, o.steps, o.warmup);
      rates[i].push_back(r.steps_per_s);
      cpus[i].push_back(r.cpu_us_per_step);
    }
  const auto diffs = differences(base, variants, side, o.steps);
  nlohmann::json rows = nlohmann::json::array();
  if (!o.json)
    std::printf("%-14s %8s %8s %10s %12s %14s %16s\n", "frame", "camera", "super", "steps/s", "CPU us/step",
                "|rgb| levels", "|depth| m");
  for (std::size_t i = 0; i < variants.size(); ++i) {
    const FrameVariant& v = variants[i];
    const double rate = median(rates[i]), cpu = median(cpus[i]);
    rows.push_back({{"frame", v.name}, {"camera_px", v.camera_px}, {"supersample", v.supersample},
                    {"steps_per_s", rate}, {"cpu_us_per_step", cpu}, {"mean_abs_rgb_levels", diffs[i].first},
                    {"mean_abs_depth_m", diffs[i].second}});
    if (!o.json)
      std::printf("%-14s %8d %8d %10.0f %12.0f %14.3f %16.5f\n", v.name.c_str(), v.camera_px, v.supersample, rate,
                  cpu, diffs[i].first, diffs[i].second);
  }
  if (o.json)
    std::printf("%s\n", nlohmann::json{{"supersample", rows}, {"network_px", side}, {"rounds", kCompareRounds}}.dump(2).c_str());
  return 0;
}

}  // namespace avt
