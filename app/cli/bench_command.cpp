#include "app/cli/bench_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "agents/registry.h"
#include "app/common/episode_runner.h"
#include "app/cli/soak_bench.h"
#include "app/cli/supersample_bench.h"
#include "app/cli/vector_bench.h"
#include "app/eval/perturbation_list.h"
#include "app/train/network_bench.h"

#include "engine/env/action_set.h"
#include "engine/env/environment.h"
#include "engine/io/target_library.h"

namespace avt {

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n == 0 ? 0 : (n % 2 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2);
}

SceneSpec bench_scene(const std::string& model) {
  SceneSpec scene;
  scene.name = "bench_" + model;
  TargetSpec target;
  target.model = model;
  target.initial.random = false;
  target.initial.p_C_T_m = scene.episode.r_star_m;
  target.initial.w_T_degps = {4, 7, 3};
  scene.targets.push_back(target);
  scene.episode.max_steps = 1000000;
  return scene;
}

// The scene `--perturb` and `--lighting` make of `scene`: the sky of issue 29 with everything on
// (shadows, specular, the Earth behind, camera and depth models) for `full`, or one part of it
// alone over plain sunlight (`lit`), so the README can say what each part costs.
SceneSpec bench_variant(SceneSpec scene, const BenchOptions& o) {
  scene = with_perturbations(o.perturb, scene);
  const std::string& part = o.lighting;
  if (part == "none") return scene;
  const bool full = part == "full";
  if (part != "sensors") {
    scene.lighting.emplace();
    scene.lighting->shadows = full || part == "shadows";
    scene.lighting->specular = full || part == "specular";
    scene.lighting->earth.visible = full || part == "earth";
    scene.lighting->earth.nadir_I = {0.0, 0.0, 1.0};  // behind the target: the camera looks along +z of I
  }
  scene.sensors.camera.enabled = full || part == "sensors";
  scene.sensors.depth.enabled = full || part == "sensors";
  return scene;
}

void add_bench_command(CLI::App& app, BenchOptions& o) {
  CLI::App* bench = app.add_subcommand("bench", "Measure environment steps/s (RGB-D 256x256) for all 18 targets");
  bench->add_option("--steps", o.steps, "Measured steps per target")->check(CLI::Range(1, 1000000))->capture_default_str();
  bench->add_option("--warmup", o.warmup, "Unmeasured steps per target")->check(CLI::Range(0, 100000))->capture_default_str();
  bench->add_flag("--json", o.json, "Print {\"targets\": {name: steps_per_s}, \"median_steps_per_s\": x}");
  bench->add_option("--agents", o.agents,
                    "Instead, measure these agents' decisions/s (Agent::act only), e.g. pbvs:kcf,pbvs:csrt");
  bench->add_flag("--vector", o.vector,
                  "Instead, measure VectorEnv's aggregate steps/s for N = 1, 2, 4, 8, 16 (batched and per-env "
                  "render) against one Environment");
  bench->add_flag("--supersample", o.supersample,
                  "Instead, compare a 256 px render area-averaged to --resolution (as the DQN's encoder does) "
                  "with native renders at camera.supersample 1, 2 and 4: steps/s and mean pixel difference");
  bench->add_option("--resolution", o.resolution,
                    "With --vector: the camera's width and height (default 256); with --supersample: the "
                    "network's (default 64), in px")
      ->check(CLI::Range(16, 4096));
  bench->add_option("--envs", o.envs, "With --vector: measure this N only")->check(CLI::Range(1, 4096));
  bench->add_option("--soak", o.soak,
                    "Run N short episodes in one process (evaluation loop and studio reset path); "
                    "print RSS and open file descriptors at the start and the end")
      ->check(CLI::Range(1, 10000000));
  bench->add_option("--soak-steps", o.soak_steps, "Control steps per soak episode")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  bench->add_option("--perturb", o.perturb,
                    "Also measure every target with these perturbations (" + perturbation_names() +
                        "), alternating with the plain scene in the same run")
      ->capture_default_str();
  bench->add_option("--lighting", o.lighting,
                    "full: also measure every target under the sky of a real orbit with everything on (shadows, "
                    "specular, the Earth behind the target, camera and depth models), alternating with the plain "
                    "scene; lit, shadows, specular, earth or sensors: that part alone (the first three over plain "
                    "sunlight)")
      ->check(CLI::IsMember({"none", "lit", "shadows", "specular", "earth", "sensors", "full"}))
      ->capture_default_str();
  bench->add_flag("--dqn", o.dqn,
                  "Instead, measure each Q-network at its default resolution: forward and update ms, decisions/s");
}

namespace {

// Median over the held-out targets at r* of an agent's decisions/s and the env's steps/s.
std::pair<double, double> agent_rates(Agent& agent, const BenchOptions& o) {
  std::vector<double> decision_rates, env_rates;
  for (const LibraryEntry& entry : TargetLibrary::shipped().split("eval")) {
    Environment env(bench_scene(entry.name));
    const EpisodeStats stats = run_headless_episode(env, agent, 1, o.warmup + o.steps);
    decision_rates.push_back(stats.decisions_per_s());
    env_rates.push_back(stats.env_steps_per_s());
  }
  return {median(decision_rates), median(env_rates)};
}

// Decisions per second of each agent on the held-out targets at r*, apart from the simulator.
int bench_agents(const BenchOptions& o) {
  nlohmann::json per_agent = nlohmann::json::object();
  if (!o.json) std::printf("%-22s %14s %14s\n", "agent", "decisions/s", "env steps/s");
  std::stringstream list(o.agents);
  std::string spec;
  while (std::getline(list, spec, ',')) {
    std::unique_ptr<Agent> agent = make_agent(spec);
    const auto [rate, env_rate] = agent_rates(*agent, o);
    per_agent[spec] = rate;
    if (!o.json) std::printf("%-22s %14.0f %14.0f\n", spec.c_str(), rate, env_rate);
  }
  if (o.json) std::printf("%s\n", nlohmann::json{{"agents", per_agent}}.dump(2).c_str());
  return 0;
}

// Each Q-network (RGB-D, history 4, its default resolution, untrained weights): forward and
// update cost, then decisions/s through the dqn:PATH agent (encode, forward, argmax).
int bench_dqn(const BenchOptions& o) {
  const std::vector<NetworkCost> costs =
      measure_network_costs(std::filesystem::temp_directory_path() / "avt_bench_dqn", std::max(20, o.steps / 2));
  nlohmann::json per_network = nlohmann::json::object();
  if (!o.json)
    std::printf("%-10s %6s %11s %11s %16s %14s\n", "network", "input", "parameters", "forward ms", "update ms (b32)",
                "decisions/s");
  for (const NetworkCost& c : costs) {
    std::unique_ptr<Agent> agent = make_agent("dqn:" + c.model.string());
    const double rate = agent_rates(*agent, o).first;
    per_network[c.net] = {{"resolution_px", c.resolution_px}, {"parameters", c.parameters},
                          {"forward_ms", c.forward_ms}, {"update_ms", c.update_ms}, {"decisions_per_s", rate}};
    if (!o.json)
      std::printf("%-10s %3dx%-3d %11ld %11.2f %16.1f %14.0f\n", c.net.c_str(), c.resolution_px, c.resolution_px,
                  c.parameters, c.forward_ms, c.update_ms, rate);
    std::fflush(stdout);  // one line per network as it finishes: ResNet-50 takes minutes
  }
  if (o.json) std::printf("%s\n", nlohmann::json{{"networks", per_network}}.dump(2).c_str());
  return 0;
}

// Steps/s of one scene: reset, warm-up, then the measured idle steps.
double steps_per_s(const SceneSpec& scene, const BenchOptions& o) {
  Environment env(scene);
  env.reset(1);
  const ChaserCommand idle = command_from_action(0, scene.chaser);
  for (int i = 0; i < o.warmup; ++i) env.step(idle);
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < o.steps; ++i) env.step(idle);
  return o.steps / std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Every library target's steps/s; with --perturb or --lighting, that variant right after the plain
// one, so both columns see the same load of this shared machine.
int bench_environment(const BenchOptions& o) {
  const bool compare = o.perturb != "none" || o.lighting != "none";
  // Parsed before any measurement, so a typo fails at once (InputError naming --perturb).
  const std::string perturb_text = describe_perturbations(bench_variant(SceneSpec{}, o)) +
                                   (o.lighting != "none" ? ", lighting " + o.lighting : "");
  nlohmann::json per_target = nlohmann::json::object(), perturbed_per_target = nlohmann::json::object();
  std::vector<double> rates, perturbed_rates;
  if (!o.json) std::printf("%-14s %9s %12s%s\n", "target", "triangles", "steps/s", compare ? "   perturbed" : "");
  for (const LibraryEntry& entry : TargetLibrary::shipped().entries()) {
    const SceneSpec scene = bench_scene(entry.name);
    const double rate = steps_per_s(scene, o);
    rates.push_back(rate);
    per_target[entry.name] = rate;
    if (!o.json) std::printf("%-14s %9d %12.0f", entry.name.c_str(), entry.triangles, rate);
    if (compare) {
      const double perturbed = steps_per_s(bench_variant(scene, o), o);
      perturbed_rates.push_back(perturbed);
      perturbed_per_target[entry.name] = perturbed;
      if (!o.json) std::printf(" %11.0f", perturbed);
    }
    if (!o.json) std::printf("\n");
    std::fflush(stdout);
  }
  if (o.json) {
    nlohmann::json out = {{"targets", per_target}, {"median_steps_per_s", median(rates)}};
    if (compare) {
      out["perturb"] = perturb_text;
      out["perturbed_targets"] = perturbed_per_target;
      out["median_perturbed_steps_per_s"] = median(perturbed_rates);
    }
    std::printf("%s\n", out.dump(2).c_str());
  } else {
    std::printf("%-14s %9s %12.0f", "median", "", median(rates));
    if (compare) std::printf(" %11.0f  (%s)", median(perturbed_rates), perturb_text.c_str());
    std::printf("\n");
  }
  return 0;
}

}  // namespace

int bench_command(const BenchOptions& o) {
  if (o.dqn) return bench_dqn(o);
  if (o.vector) return bench_vector(o);
  if (o.supersample) return bench_supersample(o);
  if (o.soak > 0) return bench_soak({o.soak, o.soak_steps, std::min(100, o.soak / 10), o.json});
  if (!o.agents.empty()) return bench_agents(o);
  return bench_environment(o);
}

}  // namespace avt
