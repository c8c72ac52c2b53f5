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

constexpr int kQuickEpisodeSteps = 60;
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
  Environment env(scene);
  std::vector<QDecision> decisions;
  run_headless_episode(env, agent, o.seed, o.steps, [&](const StepResult& r, const ChaserCommand* command) {
    if (!command) return;
    const std::vector<double>& q = decision_q(agent, o.agent);
    QDecision d;
    d.step = r.observation.step - 1;  // the decision was made on the previous frame
    d.action = discrete_action_of(*command);
    d.error_m = r.info.error_m;
    std::copy(q.begin(), q.end(), d.q.begin());
    decisions.push_back(d);
  });
  write_qmap_episode(decisions, agent.name(), scene.targets[0].model, out);
}

// 2. The spatial maps of one target: Q and the greedy action over x, y for each depth.
void study_spatial(const SceneSpec& base, Agent& agent, const QmapStudyOptions& o, const std::filesystem::path& out) {
  if (o.grid_step_m <= 0) throw InputError("command line", "--grid-step", "must be positive");
  SceneSpec scene = spatial_qmap_scene(base);
  scene.targets[0].initial.p_C_T_m = {o.half_width_m, o.half_width_m, o.depths_m.front()};
  Environment env(scene);
  // Every cell at the target's start attitude.
  const Eigen::Quaterniond q_C_T = env.reset(o.seed).info.q_C_T;
  std::vector<SpatialQmap> maps;
  for (double z : o.depths_m) {
    const SpatialQmapRequest request{QmapPlane::XY, z, o.half_width_m, o.grid_step_m};
    maps.push_back(compute_spatial_qmap(env, agent, o.agent, request, q_C_T, o.seed));
    plot_spatial_qmap(maps.back(), out / spatial_qmap_png_name(maps.back()));
  }
  write_spatial_qmap_csv(maps, out / spatial_qmap_csv_name(scene.targets[0].model));
}

// The cell centres of one axis: -w..w in `step`s, around `centre`.
std::vector<double> axis_cells(double centre, double half_width, double step) {
  const int n = static_cast<int>(std::lround(2 * half_width / step)) + 1;
  std::vector<double> cells;
  for (int i = 0; i < n; ++i) cells.push_back(centre - half_width + i * step);
  return cells;
}

}  // namespace

std::string qmap_episode_csv_name(const std::string& target) { return "qmap_episode_" + target + ".csv"; }
std::string qmap_episode_png_name(const std::string& target) { return "qmap_episode_" + target + ".png"; }

void write_qmap_episode(const std::vector<QDecision>& decisions, const std::string& agent_name,
                        const std::string& target, const std::filesystem::path& out) {
  CsvWriter csv(out / qmap_episode_csv_name(target), with_q_columns({"step", "action", "error_m"}));
  std::ostringstream grid, chosen;
  for (const QDecision& d : decisions) {
    std::vector<std::string> cells = {std::to_string(d.step), std::to_string(d.action), csv_number(d.error_m)};
    for (int a = 0; a < kActionCount; ++a) {
      cells.push_back(csv_number(d.q[a]));
      grid << d.step << ' ' << a << ' ' << d.q[a] << '\n';
    }
    csv.write_row(cells);
    chosen << d.step << ' ' << d.action << '\n';
  }
  csv.close();
  render_gnuplot_png(gnuplot_datablock("q", grid.str()) + gnuplot_datablock("a", chosen.str()) +
                         "set title \"Q(s,a) along an episode: " + agent_name + ", " + target +
                         " (dots: chosen action)\" noenhanced\nset xlabel 'step'\nset ylabel 'action'\n"
                         "set ytics 0,1,10\nset yrange [-0.5:10.5]\nset xrange [-0.5:*]\nset cblabel 'Q'\n"
                         "set palette rgb 33,13,10\nset key outside top right\n"
                         "plot $q using 1:2:3 with image notitle, $a using 1:2 with points pt 7 ps 0.5 lc rgb 'black' "
                         "title 'chosen'\n",
                     out / qmap_episode_png_name(target), 1100, 450);
}

const char* to_string(QmapPlane plane) { return plane == QmapPlane::XY ? "xy" : "xz"; }

SceneSpec spatial_qmap_scene(const SceneSpec& base) {
  SceneSpec scene = base;
  scene.targets.resize(1);
  TargetSpec& t = scene.targets[0];
  t.motion = MotionPreset::None;
  t.initial.random = false;
  t.initial.v_C_T_mps.setZero();
  t.initial.w_T_degps.setZero();
  scene.episode.patience_steps = kNeverLost;
  scene.episode.max_steps = kNeverLost;
  scene.episode.lost_distance_m = 1e6;
  return scene;
}

SpatialQmap compute_spatial_qmap(Environment& env, Agent& agent, const std::string& agent_spec,
                                 const SpatialQmapRequest& request, const Eigen::Quaterniond& q_C_T,
                                 std::uint64_t seed, const StudyProgress& progress) {
  if (request.grid_step_m <= 0) throw InputError("command line", "--grid-step", "must be positive");
  const TargetSpec& t = env.world()->scene().targets.at(0);
  SpatialQmap map;
  map.target = target_name(t);
  map.agent_name = agent.name();
  map.request = request;
  const double w = request.half_width_m, step = request.grid_step_m;
  const std::vector<double> xs = axis_cells(0, w, step);
  // x-y: y down the rows at depth level; x-z: z (around r*'s depth) down the rows at height level.
  const bool xy = request.plane == QmapPlane::XY;
  const std::vector<double> ys = axis_cells(xy ? 0 : env.world()->scene().episode.r_star_m.z(), w, step);
  map.columns = static_cast<int>(xs.size());
  map.rows = static_cast<int>(ys.size());
  map.column_m = xs;
  map.row_m = ys;
  map.q_min = 1e300;
  map.q_max = -1e300;
  for (double v : ys)
    for (double x : xs) {
      const Eigen::Vector3d goal = xy ? Eigen::Vector3d(x, v, request.level_m) : Eigen::Vector3d(x, request.level_m, v);
      const StepResult& r = env.place_target(0, goal, q_C_T);
      agent.reset(make_agent_context(env.world()->scene(), env.world()->intrinsics(), seed));  // history = this frame only
      decide(agent, r);
      const std::vector<double>& q = decision_q(agent, agent_spec);
      SpatialQmapCell cell;
      cell.p_C_T_m = r.info.p_C_T_m;
      std::vector<float> qf(q.begin(), q.end());
      cell.greedy = greedy_action(qf.data(), kActionCount);
      for (int a = 0; a < kActionCount; ++a) {
        cell.q[a] = q[a];
        map.q_min = std::min(map.q_min, q[a]);
        map.q_max = std::max(map.q_max, q[a]);
      }
      map.cells.push_back(cell);
      report_progress(progress, static_cast<int>(map.cells.size()), map.columns * map.rows);
    }
  return map;
}

std::string spatial_qmap_csv_name(const std::string& target) { return "qmap_spatial_" + target + ".csv"; }

void write_spatial_qmap_csv(const std::vector<SpatialQmap>& maps, const std::filesystem::path& path) {
  CsvWriter csv(path, with_q_columns({"x_m", "y_m", "z_m", "greedy"}));
  for (const SpatialQmap& map : maps)
    for (const SpatialQmapCell& c : map.cells) {
      std::vector<std::string> cells = {csv_number(c.p_C_T_m.x()), csv_number(c.p_C_T_m.y()),
                                        csv_number(c.p_C_T_m.z()), std::to_string(c.greedy)};
      for (int a = 0; a < kActionCount; ++a) cells.push_back(csv_number(c.q[a]));
      csv.write_row(cells);
    }
  csv.close();
}

std::string spatial_qmap_png_name(const SpatialQmap& map) {
  const char* axis = map.request.plane == QmapPlane::XY ? "_z" : "_y";
  return "qmap_spatial_" + map.target + axis + csv_number(map.request.level_m) + ".png";
}

void plot_spatial_qmap(const SpatialQmap& map, const std::filesystem::path& png) {
  const bool xy = map.request.plane == QmapPlane::XY;
  // The grid as set (not as seen): cells line up with the image even with tiny physics drift.
  std::ostringstream rows;
  for (int iy = 0; iy < map.rows; ++iy)
    for (int ix = 0; ix < map.columns; ++ix) {
      const SpatialQmapCell& c = map.at(ix, iy);
      rows << map.column_m[ix] << ' ' << map.row_m[iy] << ' ' << c.greedy;
      for (int a = 0; a < kActionCount; ++a) rows << ' ' << c.q[a];
      rows << '\n';
    }
  // Twelve panels on one colour scale: Q of each action, then the greedy action (discrete palette).
  const std::string where = xy ? "z = " + csv_number(map.request.level_m) + " m" : "y = " + csv_number(map.request.level_m) + " m";
  const std::string view = xy ? "x right, y down, r* at the centre when z = 5" : "x right, z down";
  std::string commands = gnuplot_datablock("g", rows.str()) + "set multiplot layout 3,4 title \"Q over target "
                         "offsets at " + where + ": " + map.agent_name + ", " + map.target + " (" + view +
                         ")\" noenhanced\nset size ratio -1\nset yrange [*:*] reverse\nset xlabel 'x (m)'\n"
                         "set ylabel '" + (xy ? "y (m)" : "z (m)") + "'\nset palette rgb 33,13,10\nset key off\n"
                         "set cbrange [" + csv_number(map.q_min) + ":" + csv_number(std::max(map.q_max, map.q_min + 1e-6)) + "]\n";
  for (int a = 0; a < kActionCount; ++a)
    commands += "set title 'Q, action " + std::to_string(a) + "'\nplot $g using 1:2:" + std::to_string(4 + a) +
                " with image\n";
  commands += "set title 'greedy action'\nset palette maxcolors 11\nset cbrange [-0.5:10.5]\nset cbtics 0,1,10\n"
              "plot $g using 1:2:3 with image\nunset multiplot\n";
  render_gnuplot_png(commands, png, 1400, 1050);
}

void run_qmap_study(QmapStudyOptions o) {
  std::vector<std::string> targets = target_models(o.targets);
  if (o.quick) {
    targets.resize(1);
    o.steps = std::min(o.steps, kQuickEpisodeSteps);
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
