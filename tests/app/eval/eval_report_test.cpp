// summary.json and report.md of `avt eval`, from known episodes: the figures are the means the
// paper defines (AEL: mean length, AER: mean return), overall and per target.
#include "app/eval/eval_report.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace avt {
namespace {

EpisodeRow row(const std::string& target, int length, double episode_return, int collisions = 0) {
  EpisodeRow r;
  r.target = target;
  r.length = length;
  r.episode_return = episode_return;
  r.truncated = length == 1000;
  r.terminated = !r.truncated;
  r.collisions = collisions;
  r.decisions_per_s = 100;
  r.env_steps_per_s = 200;
  return r;
}

EvalResult known_result() {
  EvalResult r;
  r.options.agent = "random";
  r.options.scene = std::string(AVT_SOURCE_DIR) + "/scenes/experiments/base.json";
  r.options.repeats = 2;
  r.agent_name = "random";
  r.perturbations = "none";
  r.rows = {row("capsule_03", 1000, 400), row("capsule_03", 500, -100, 3), row("asteroid_05", 100, -600)};
  r.planned_episodes = 4;
  return r;
}

TEST(EvalReport, SummaryHoldsThePaperMeansOverallAndPerTarget) {
  const nlohmann::json s = eval_summary_json(known_result());
  EXPECT_EQ(s["overall"]["episodes"], 3);
  EXPECT_DOUBLE_EQ(s["overall"]["ael"].get<double>(), (1000 + 500 + 100) / 3.0);
  EXPECT_DOUBLE_EQ(s["overall"]["aer"].get<double>(), (400 - 100 - 600) / 3.0);
  EXPECT_DOUBLE_EQ(s["per_target"]["capsule_03"]["ael"].get<double>(), 750);
  EXPECT_DOUBLE_EQ(s["per_target"]["capsule_03"]["aer"].get<double>(), 150);
  EXPECT_DOUBLE_EQ(s["per_target"]["capsule_03"]["truncated_share"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(s["per_target"]["asteroid_05"]["aer"].get<double>(), -600);
  EXPECT_FALSE(s.contains("allowed_mismatches"));
}

// report.md of `r`, written to a temporary file and read back.
std::string report_text(const EvalResult& r) {
  const auto path = std::filesystem::temp_directory_path() / ("avt_report_text_" + std::to_string(::getpid()) + ".md");
  write_eval_report(r, path);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::filesystem::remove(path);
  return text.str();
}

TEST(EvalReport, AllowedMismatchesAreRecorded) {
  EvalResult r = known_result();
  r.allowed_mismatches = {"scene chaser.actuator is \"force\", model m needs \"position\""};
  EXPECT_EQ(eval_summary_json(r)["allowed_mismatches"].size(), 1u);
}

TEST(EvalReport, MarkdownStatesTheFiguresAndAnInterruption) {
  EvalResult r = known_result();
  r.interrupted = true;
  const auto path = std::filesystem::temp_directory_path() / ("avt_report_" + std::to_string(::getpid()) + ".md");
  write_eval_report(r, path);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string md = text.str();
  EXPECT_NE(md.find("**Interrupted**: 3 of 4 episodes finished."), std::string::npos);
  EXPECT_NE(md.find("| 533.33 ± "), std::string::npos) << md;  // overall AEL
  EXPECT_NE(md.find("| capsule_03 | 2 | 750.00 | 150.00 | 0.50 | 3 |"), std::string::npos) << md;
  std::filesystem::remove(path);
}

// Every row of `r` as the orbit issue writes them: 3 m/s and 0.15 kg.
void give_fuel(EvalResult& r) {
  for (EpisodeRow& row : r.rows) {
    row.delta_v_mps = 3.0;
    row.propellant_kg = 0.15;
    row.fuel_known = true;
  }
}

TEST(EvalReport, FuelAppearsOnlyForResultsThatCarryIt) {
  EvalResult r = known_result();
  // Results written before the fuel columns: summary and report as they were.
  EXPECT_FALSE(eval_summary_json(r)["overall"].contains("delta_v_mps"));
  give_fuel(r);
  const nlohmann::json s = eval_summary_json(r);
  EXPECT_DOUBLE_EQ(s["overall"]["delta_v_mps"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(s["per_target"]["capsule_03"]["propellant_kg"].get<double>(), 0.15);
  const std::string md = report_text(r);
  EXPECT_NE(md.find("| capsule_03 | 2 | 750.00 | 150.00 | 0.50 | 3 | 3.000 | 0.1500 |"), std::string::npos) << md;
}

TEST(EvalReport, PointingErrorAppearsOnlyForResultsThatCarryIt) {
  EvalResult r = known_result();
  EXPECT_FALSE(eval_summary_json(r)["overall"].contains("pointing_error_deg"));
  give_fuel(r);
  for (EpisodeRow& row : r.rows) {
    row.pointing_error_deg = 2.25;
    row.pointing_known = true;
  }
  EXPECT_DOUBLE_EQ(eval_summary_json(r)["per_target"]["capsule_03"]["pointing_error_deg"].get<double>(), 2.25);
  const std::string md = report_text(r);
  EXPECT_NE(md.find("| capsule_03 | 2 | 750.00 | 150.00 | 0.50 | 3 | 3.000 | 0.1500 | 2.25 |"), std::string::npos) << md;
  EXPECT_NE(md.find("|---|---|---|---|---|---|---|---|---|\n"), std::string::npos);
}

TEST(EvalReport, NumbersAndTheRewardAreWrittenOut) {
  EXPECT_EQ(markdown_number(381.744, 2), "381.74");
  EXPECT_EQ(markdown_number(-0.5, 0), "-0");
  EpisodeSpec e;
  const std::string text = reward_description(e);
  EXPECT_NE(text.find("r = (1 in view, -5 out of view) - 1.00 * |p_C_T - r*|, r* = (0.0, 0.0, 5.0) m"),
            std::string::npos)
      << text;
  e.fuel_weight = 0.5;
  EXPECT_NE(reward_description(e).find("- 1.00 * |p_C_T - r*| - 0.50 * |delta-v of the step|, r*"), std::string::npos)
      << reward_description(e);
}

}  // namespace
}  // namespace avt
