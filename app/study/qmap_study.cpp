#include "app/study/qmap_study.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "agents/dqn/q_model.h"
#include "agents/agent_fit.h"
#include "agents/registry.h"
#include "app/common/episode_runner.h"
#include "app/report/gnuplot.h"
#include "app/study/held_chaser_agent.h"
#include "app/train/training_scene.h"
#include "engine/env/action_set.h"
#include "engine/env/environment.h"
#include "engine/io/csv_writer.h"
#include "engine/io/input_error.h"
#include "engine/scene/scene_json.h"
#include "engine/io/atomic_file.h"

namespace avt {

namespace {

constexpr int kQuickSteps = 60;
constexpr double kQuickGridStepM = 1.0;
constexpr int kNeverLost = 1000000000;  // steps: grid cells may lie outside the view on purpose

std::vector<std::string> with_q_columns(std::vector<std::string> header) {
  for (int a = 0; a < kActionCount; ++a) header.push_back("q" + std::to_string(a));
  return header;
}

// Q-values of the decision just made; an agent without them cannot be studied here.
const std::vector<double>& decision_q(const Agent& agent, const std::string& spec) {
  const std::vector<double>& q = agent.telemetry().q_values;
  if (static_cast<int>(q.size()) != kActionCount)
    throw InputError("command line", "--agent", "\"" + spec + "\" reports no Q-values (use dqn:PATH)");
  return q;
}

// 1. One recorded episode: actions x time heatmap of Q with the chosen action marked.
void study_episode(const SceneSpec& scene, Agent& agent, const QmapStudyOptions& o, const std::filesystem::path& out) {
  const std::string target = scene.targets[0].model;
  Environment env(scene);
  CsvWriter csv(out / ("qmap_episode_" + target + ".csv"), with_q_columns({"step", "action", "error_m"}));
  std::ostringstream grid, chosen;
  run_headless_episode(env, agent, o.seed, o.steps, [&](const StepResult& r, const ChaserCommand* command) {
    if (!command) return;
    const std::vector<double>& q = decision_q(agent, o.agent);
    const int step = r.observation.step - 1;  // the decision was made on the previous frame
    std::vector<std::string> cells = {std::to_string(step), std::to_string(discrete_action_of(*command)),
                                      csv_number(r.info.error_m)};
    for (int a = 0; a < kActionCount; ++a) {
      cells.push_back(csv_number(q[a]));
      grid << step << ' ' << a << ' ' << q[a] << '\n';
    }
    csv.write_row(cells);
    chosen << step << ' ' << discrete_action_of(*command) << '\n';
  });
  csv.close();
  render_gnuplot_png(gnuplot_datablock("q", grid.str()) + gnuplot_datablock("a", chosen.str()) +
                         "set title \"Q(s,a) along an episode: " + agent.name() + ", " + target +
                         " (dots: chosen action)\" noenhanced\nset xlabel 'step'\nset ylabel 'action'\n"
                         "set ytics 0,1,10\nset yrange [-0.5:10.5]\nset xrange [-0.5:*]\nset cblabel 'Q'\n"
                         "set palette rgb 33,13,10\nset key outside top right\n"
                         "plot $q using 1:2:3 with image notitle, $a using 1:2 with points pt 7 ps 0.5 lc rgb 'black' "
                         "title 'chosen'\n",
                     out / ("qmap_episode_" + target + ".png"), 1100, 450);
}

// 2. The spatial map of one target: Q and the greedy action over x, y for each depth.
void study_spatial(const SceneSpec& base, Agent& agent, const QmapStudyOptions& o, const std::filesystem::path& out) {
  SceneSpec scene = base;
  TargetSpec& t = scene.targets[0];
  const double w = o.half_width_m, step = o.grid_step_m;
  t.motion = MotionPreset::None;
  t.initial.random = false;
  t.initial.p_C_T_m = {w, w, o.depths_m.front()};
  t.initial.v_C_T_mps.setZero();
  t.initial.w_T_degps.setZero();
  scene.chaser.actuator = ActuatorMode::Position;
  scene.episode.patience_steps = kNeverLost;
  scene.episode.max_steps = kNeverLost;
  scene.episode.lost_distance_m = 1e6;
  if (step <= 0) throw InputError("command line", "--grid-step", "must be positive");
  Environment env(scene);
  // The target is set on each cell directly (Environment::place_target), at its start attitude.
  const Eigen::Quaterniond q_C_T = env.reset(o.seed).info.q_C_T;
  const int n = static_cast<int>(std::lround(2 * w / step)) + 1;
  CsvWriter csv(out / ("qmap_spatial_" + t.model + ".csv"), with_q_columns({"x_m", "y_m", "z_m", "greedy"}));
  for (double z : o.depths_m) {
    std::ostringstream rows;
    double q_min = 1e300, q_max = -1e300;
    for (int iy = 0; iy < n; ++iy)
      for (int ix = 0; ix < n; ++ix) {
        const Eigen::Vector3d goal(-w + ix * step, -w + iy * step, z);
        const StepResult& r = env.place_target(0, goal, q_C_T);
        agent.reset(make_agent_context(env.scene(), env.intrinsics(), o.seed));  // history = this frame only
        decide(agent, r);
        const std::vector<double>& q = decision_q(agent, o.agent);
        std::vector<float> qf(q.begin(), q.end());
        const int greedy = greedy_action(qf.data(), kActionCount);
        std::vector<std::string> cells = {csv_number(r.info.p_C_T.x()), csv_number(r.info.p_C_T.y()),
                                          csv_number(r.info.p_C_T.z()), std::to_string(greedy)};
        rows << goal.x() << ' ' << goal.y() << ' ' << greedy;
        for (int a = 0; a < kActionCount; ++a) {
          cells.push_back(csv_number(q[a]));
          rows << ' ' << q[a];
          q_min = std::min(q_min, q[a]);
          q_max = std::max(q_max, q[a]);
        }
        rows << '\n';
        csv.write_row(cells);
      }
    // Twelve panels on one colour scale: Q of each action, then the greedy action (discrete palette).
    std::string commands = gnuplot_datablock("g", rows.str()) + "set multiplot layout 3,4 title \"Q over target "
                           "offsets at z = " + csv_number(z) + " m: " + agent.name() + ", " + t.model +
                           " (x right, y down, r* at the centre when z = 5)\" noenhanced\n"
                           "set size ratio -1\nset yrange [*:*] reverse\nset xlabel 'x (m)'\nset ylabel 'y (m)'\n"
                           "set palette rgb 33,13,10\nset key off\nset cbrange [" + csv_number(q_min) + ":" +
                           csv_number(std::max(q_max, q_min + 1e-6)) + "]\n";
    for (int a = 0; a < kActionCount; ++a)
      commands += "set title 'Q, action " + std::to_string(a) + "'\nplot $g using 1:2:" + std::to_string(4 + a) +
                  " with image\n";
    commands += "set title 'greedy action'\nset palette maxcolors 11\nset cbrange [-0.5:10.5]\nset cbtics 0,1,10\n"
                "plot $g using 1:2:3 with image\nunset multiplot\n";
    render_gnuplot_png(commands, out / ("qmap_spatial_" + t.model + "_z" + csv_number(z) + ".png"), 1400, 1050);
  }
  csv.close();
}

}  // namespace

void run_qmap_study(QmapStudyOptions o) {
  std::vector<std::string> targets = target_models(o.targets);
  if (o.quick) {
    targets.resize(1);
    o.steps = std::min(o.steps, kQuickSteps);
    o.grid_step_m = kQuickGridStepM;
    o.depths_m = {3, 5, 7};
  }
  std::unique_ptr<Agent> agent = make_agent(o.agent);
  SceneSpec base = load_scene(o.scene);
  base.chaser.actuator = ActuatorMode::Position;
  check_agent_fits(*agent, base, o.allow_mismatch);  // before any work (agents/agent_fit.h)
  const std::filesystem::path out(o.out);
  create_output_folder(out);
  for (const std::string& target : targets) {
    const SceneSpec scene = scene_with_model(base, target);
    study_episode(scene, *agent, o, out);
    study_spatial(scene, *agent, o, out);
  }
}

}  // namespace avt
