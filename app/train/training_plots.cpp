#include "app/train/training_plots.h"

#include <sstream>

#include "app/report/gnuplot.h"

namespace avt {

namespace {

constexpr int kSmoothingEpisodes = 10;  // window of the moving average drawn over the raw curve

std::string columns(const std::vector<double>& x, const std::vector<double>& y) {
  std::ostringstream rows;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) rows << x[i] << ' ' << y[i] << '\n';
  return rows.str();
}

std::vector<double> moving_average(const std::vector<double>& y) {
  std::vector<double> mean(y.size());
  double sum = 0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    sum += y[i] - (i >= kSmoothingEpisodes ? y[i - kSmoothingEpisodes] : 0);
    mean[i] = sum / static_cast<double>(std::min<std::size_t>(i + 1, kSmoothingEpisodes));
  }
  return mean;
}

}  // namespace

void write_training_curves(const TrainingCurves& c, const std::filesystem::path& png) {
  if (c.episode.empty()) return;
  std::string commands = gnuplot_datablock("len", columns(c.episode, c.length)) +
                         gnuplot_datablock("lenavg", columns(c.episode, moving_average(c.length))) +
                         gnuplot_datablock("q", columns(c.episode, c.mean_max_q)) +
                         gnuplot_datablock("qavg", columns(c.episode, moving_average(c.mean_max_q)));
  const bool evaluated = !c.eval_episode.empty();
  if (evaluated) commands += gnuplot_datablock("eval", columns(c.eval_episode, c.eval_ael));
  // Two panels, as in Fig. 14: (a) lengths, (b) action values.
  commands += "set multiplot layout 2,1 title \"Training curves: " + c.title + "\" noenhanced\n"
              "set grid\nset xlabel 'episode'\nset key top left\n"
              "set ylabel 'episode length (steps)'\nset yrange [0:1050]\n"
              "plot $len using 1:2 with points pt 7 ps 0.4 lc rgb '#9ab' title 'training episode', "
              "$lenavg using 1:2 with lines lw 2 lc rgb '#036' title 'mean of 10'" +
              std::string(evaluated ? ", $eval using 1:2 with linespoints lw 2 pt 5 lc rgb '#c40' "
                                      "title 'held-out AEL (greedy)'"
                                    : "") +
              "\nset ylabel 'mean max_a Q(s,a)' noenhanced\nset yrange [*:*]\n"
              "plot $q using 1:2 with points pt 7 ps 0.4 lc rgb '#ab9' title 'training episode', "
              "$qavg using 1:2 with lines lw 2 lc rgb '#360' title 'mean of 10'\nunset multiplot\n";
  render_gnuplot_png(commands, png, 900, 700);
}

}  // namespace avt
