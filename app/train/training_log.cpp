#include "app/train/training_log.h"

#include <cmath>

#include "engine/io/csv_writer.h"

namespace avt {

namespace {

const std::vector<std::string> kEpisodeHeader = {"episode", "target", "length", "return", "mean_max_q", "loss",
                                                 "epsilon", "env_steps", "updates", "wall_s"};
const std::vector<std::string> kEvalHeader = {"episode", "ael", "aer", "ael_std", "aer_std", "episodes",
                                              "decisions_per_s", "wall_s"};

// An empty cell for "no value" (an episode without updates has no loss).
std::string cell(double value) { return std::isnan(value) ? "" : csv_number(value); }
double number(const std::string& text) { return text.empty() ? std::nan("") : std::stod(text); }

}  // namespace

TrainingLog::TrainingLog(const std::filesystem::path& folder, int first_episode)
    : episodes_(folder / "log.csv", kEpisodeHeader, first_episode),
      evals_(folder / "eval.csv", kEvalHeader, first_episode + 1) {}

void TrainingLog::write_episode(const EpisodeLogRow& r) {
  episodes_.write_row({std::to_string(r.episode), r.target, std::to_string(r.length), csv_number(r.episode_return),
                       csv_number(r.mean_max_q), cell(r.loss), csv_number(r.epsilon), std::to_string(r.env_steps),
                       std::to_string(r.updates), csv_number(r.wall_s)});
}

void TrainingLog::write_eval(int episode, const Aggregate& a, double wall_s) {
  evals_.write_row({std::to_string(episode), csv_number(a.ael), csv_number(a.aer), csv_number(a.ael_std),
                    csv_number(a.aer_std), std::to_string(a.episodes), csv_number(a.decisions_per_s),
                    csv_number(wall_s)});
}

TrainingCurves TrainingLog::curves(const std::string& title) const {
  TrainingCurves curves;
  curves.title = title;
  for (const auto& row : episodes_.rows()) {
    curves.episode.push_back(number(row[0]));
    curves.length.push_back(number(row[2]));
    curves.mean_max_q.push_back(number(row[4]));
  }
  for (const auto& row : evals_.rows()) {
    curves.eval_episode.push_back(number(row[0]));
    curves.eval_ael.push_back(number(row[1]));
  }
  return curves;
}

void TrainingLog::close() {
  episodes_.close();
  evals_.close();
}

}  // namespace avt
