#include "app/report/action_histogram_plot.h"

#include <sstream>

#include "app/report/gnuplot.h"

namespace avt {

void plot_action_histogram(const ActionStatistics& s, const std::string& title, const std::filesystem::path& png) {
  // One row per action: its share in each phase; the legend carries each phase's decisions.
  std::ostringstream rows;
  rows << "action";
  for (EpisodePhase p : {EpisodePhase::Approach, EpisodePhase::Tracking, EpisodePhase::Lost})
    rows << " \"" << to_string(p) << " (" << s.phase_steps(p) << ")\"";
  rows << '\n';
  for (int a = 0; a < kActionCount; ++a)
    rows << a << ' ' << s.share(EpisodePhase::Approach, a) << ' ' << s.share(EpisodePhase::Tracking, a) << ' '
         << s.share(EpisodePhase::Lost, a) << '\n';
  render_gnuplot_png(gnuplot_datablock("a", rows.str()) + "set title \"" + title +
                         "\" noenhanced\nset style data histograms\nset style histogram clustered gap 1\n"
                         "set style fill solid 0.8 noborder\nset grid ytics\nset xlabel 'action'\n"
                         "set ylabel 'share of the phase''s decisions'\nset yrange [0:1]\n"
                         "set key top right noenhanced\n"
                         "plot for [i=2:4] $a using i:xtic(1) title columnhead\n",
                     png, 900, 500);
}

}  // namespace avt
