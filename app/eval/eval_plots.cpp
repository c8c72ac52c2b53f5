#include "app/eval/eval_plots.h"

#include "engine/io/image_file.h"

#include <opencv2/imgproc.hpp>
#include <sstream>

#include "app/report/action_histogram_plot.h"
#include "app/report/gnuplot.h"
#include "engine/image/cv_image.h"
#include "engine/io/atomic_file.h"

namespace avt {

namespace {

// Gnuplot titles must not contain unescaped quotes or underscores (enhanced text).
std::string plain(std::string text) {
  for (char& c : text)
    if (c == '_' || c == '"') c = ' ';
  return text;
}

void plot_error_over_time(const EvalResult& result, const std::filesystem::path& png) {
  std::string commands, plot = "plot ";
  for (std::size_t i = 0; i < result.traces.size(); ++i) {
    const EpisodeTrace& trace = result.traces[i];
    std::ostringstream rows;
    for (std::size_t k = 0; k < trace.time_s.size(); ++k) rows << trace.time_s[k] << ' ' << trace.error_m[k] << '\n';
    commands += gnuplot_datablock("e" + std::to_string(i), rows.str());
    plot += std::string(i ? ", " : "") + "$e" + std::to_string(i) + " using 1:2 with lines lw 2 title \"" +
            plain(trace.label) + "\"";
  }
  commands += "set title \"Tracking error e = |p_C_T - r*| (" + plain(result.agent_name) + ", " +
              result.options.actuator + ")\" noenhanced\nset xlabel 'time (s)'\nset ylabel 'e (m)'\nset grid\n"
              "set key top left\n" + plot + "\n";
  render_gnuplot_png(commands, png);
}

void plot_trajectories(const EvalResult& result, const std::filesystem::path& png) {
  std::string commands, plot = "splot ";
  for (std::size_t i = 0; i < result.traces.size(); ++i) {
    const EpisodeTrace& trace = result.traces[i];
    std::ostringstream chaser, target;
    for (std::size_t k = 0; k < trace.chaser_I.size(); ++k) {
      chaser << trace.chaser_I[k].x() << ' ' << trace.chaser_I[k].z() << ' ' << -trace.chaser_I[k].y() << '\n';
      target << trace.target_I[k].x() << ' ' << trace.target_I[k].z() << ' ' << -trace.target_I[k].y() << '\n';
    }
    const std::string n = std::to_string(i);
    commands += gnuplot_datablock("c" + n, chaser.str()) + gnuplot_datablock("t" + n, target.str());
    plot += std::string(i ? ", " : "") + "$c" + n + " with lines lw 2 lc " + std::to_string(i + 1) + " title \"chaser " +
            plain(trace.label) + "\", $t" + n + " with lines dt 2 lw 2 lc " + std::to_string(i + 1) +
            " title \"target " + plain(trace.label) + "\"";
  }
  // Plotted as x right, z forward, -y up so "up" on the page is up in the camera.
  commands += "set title \"Chaser (solid) and target (dashed) trajectories in I\" noenhanced\n"
              "set xlabel 'x (m)'\nset ylabel 'z (m)'\nset zlabel 'up = -y (m)'\nset grid\nset view 60,30\n"
              "set key outside right\n" + plot + "\n";
  render_gnuplot_png(commands, png, 1000, 600);
}

void plot_ael_by_target(const EvalResult& result, const std::filesystem::path& png) {
  std::ostringstream rows;
  for (const auto& [target, a] : aggregate_by_target(result.rows))
    rows << '"' << plain(target) << "\" " << a.ael << ' ' << a.ael_std << '\n';
  const std::string commands = gnuplot_datablock("a", rows.str()) +
                               "set title \"AEL per target (" + plain(result.agent_name) + ", " +
                               result.options.actuator + ", " + result.perturbations +
                               ")\" noenhanced\nset ylabel 'episode length (steps)'\nset yrange [0:*]\n"
                               "set style fill solid 0.6\nset boxwidth 0.6\nset grid ytics\nset xtics rotate by -30\n"
                               "plot $a using 0:2:xtic(1) with boxes notitle, $a using 0:2:3 with yerrorbars lc "
                               "rgb 'black' notitle\n";
  render_gnuplot_png(commands, png);
}

// Side-by-side frames of episode 0 with the agent's box (green) and the true box (red).
void write_frame_strip(const EvalResult& result, const std::filesystem::path& png) {
  cv::Mat strip;
  cv::hconcat(result.frame_strip, strip);
  write_image_rgb(image_from_cv<Image8u3>(strip), png);
}

}  // namespace

void write_eval_plots(const EvalResult& result, const std::filesystem::path& out) {
  if (result.rows.empty()) return;
  plot_error_over_time(result, out / "tracking_error.png");
  plot_trajectories(result, out / "trajectories.png");
  plot_ael_by_target(result, out / "ael_by_target.png");
  if (!result.frame_strip.empty()) write_frame_strip(result, out / "frames.png");
  for (const auto& [target, actions] : actions_by_target(result.rows))
    if (actions.steps() > 0)
      plot_action_histogram(actions, "Actions of " + result.agent_name + " on " + target + " (" +
                                         std::to_string(actions.steps()) + " decisions)",
                            out / action_histogram_file(target));
}

std::string action_histogram_file(const std::string& target) { return "actions_" + target + ".png"; }

}  // namespace avt
