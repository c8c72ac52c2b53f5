#include "app/eval/eval_report.h"

#include <cstdio>
#include <sstream>

#include "app/eval/eval_plots.h"
#include "app/eval/paper_reference.h"
#include "engine/io/atomic_file.h"
#include "engine/scene/scene_json.h"

namespace avt {

namespace {

nlohmann::json aggregate_json(const Aggregate& a) {
  nlohmann::json json = {{"episodes", a.episodes},         {"ael", a.ael},
                         {"aer", a.aer},                   {"ael_std", a.ael_std},
                         {"aer_std", a.aer_std},           {"decisions_per_s", a.decisions_per_s},
                         {"env_steps_per_s", a.env_steps_per_s}, {"truncated_share", a.truncated_share}};
  // Only from results that carry it, so summaries rescored from older results read as before.
  if (a.fuel_known) {
    json["delta_v_mps"] = a.delta_v_mps;
    json["propellant_kg"] = a.propellant_kg;
  }
  if (a.pointing_known) json["pointing_error_deg"] = a.pointing_error_deg;
  return json;
}

// Per target: the decisions of each phase, the most chosen action and its share, and the
// histogram that eval_plots drew (results without action counts get a note instead).
void write_actions_section(std::ostringstream& md, const std::vector<EpisodeRow>& rows) {
  md << "\n## Actions per target\n\nDecisions per episode phase (approach: in view, not yet within "
     << ActionStatistics::kTrackingToleranceM << " m of r*; tracking: after that; lost: out of view), as `avt run`'s "
        "actions.csv counts them.\n\n| target | decisions | approach | tracking | lost | most chosen (share) |\n"
        "|---|---|---|---|---|---|\n";
  const std::map<std::string, ActionStatistics> by_target = actions_by_target(rows);
  bool any = false;
  for (const auto& [target, s] : by_target) {
    if (s.steps() == 0) continue;
    any = true;
    int most = 0;
    for (int a = 1; a < kActionCount; ++a)
      if (s.action_steps(a) > s.action_steps(most)) most = a;
    md << "| " << target << " | " << s.steps() << " | " << s.phase_steps(EpisodePhase::Approach) << " | "
       << s.phase_steps(EpisodePhase::Tracking) << " | " << s.phase_steps(EpisodePhase::Lost) << " | " << most << " ("
       << markdown_number(100 * s.share(most), 1) << " %) |\n";
  }
  if (!any) {
    md << "\n(These results were written without action counts.)\n";
    return;
  }
  md << "\n";
  for (const auto& [target, s] : by_target)
    if (s.steps() > 0) md << "![actions on " << target << "](" << action_histogram_file(target) << ")\n\n";
}

nlohmann::json per_target_json(const std::vector<EpisodeRow>& rows) {
  nlohmann::json per_target = nlohmann::json::object();
  for (const auto& [target, a] : aggregate_by_target(rows)) per_target[target] = aggregate_json(a);
  return per_target;
}

// How the speeds are averaged; a summary without this key predates per-decision weighting.
constexpr const char* kSpeedWeighting = "all decisions / all time";

}  // namespace

std::string markdown_number(double value, int decimals) {
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string reward_description(const EpisodeSpec& e) {
  // The fuel term only when on, so the reports of scenes without it read as before.
  const std::string fuel = e.fuel_weight == 0 ? "" : " - " + markdown_number(e.fuel_weight, 2) + " * |delta-v of the step|";
  return "r = (" + markdown_number(e.in_view_reward, 0) + " in view, " + markdown_number(e.out_of_view_reward, 0) +
         " out of view) - " + markdown_number(e.lambda, 2) + " * |p_C_T - r*|" + fuel + ", r* = (" +
         markdown_number(e.r_star_m.x(), 1) + ", " + markdown_number(e.r_star_m.y(), 1) + ", " +
         markdown_number(e.r_star_m.z(), 1) + ") m; terminated after more than " + std::to_string(e.patience_steps) +
         " consecutive lost steps (out of view or e > " + markdown_number(e.lost_distance_m, 0) +
         " m), truncated at " + std::to_string(e.max_steps) + " steps";
}

void rescore_summary(nlohmann::json& summary, const std::vector<EpisodeRow>& rows) {
  summary["overall"] = aggregate_json(aggregate(rows));
  summary["per_target"] = per_target_json(rows);
  summary["speed_weighting"] = kSpeedWeighting;
}

nlohmann::json eval_summary_json(const EvalResult& r) {
  const EvalOptions& o = r.options;
  nlohmann::json summary = {
      {"agent", o.agent},
      {"agent_name", r.agent_name},
      {"actuator", o.actuator},
      {"perturbations", r.perturbations},
      {"split", o.targets.empty() ? o.split : "custom"},
      {"repeats", o.repeats},
      {"seed", o.seed},
      {"scene", o.scene},
      {"planned_episodes", r.planned_episodes},
      {"interrupted", r.interrupted},
      {"wall_s", r.wall_s},
      {"overall", aggregate_json(aggregate(r.rows))},
      {"per_target", per_target_json(r.rows)},
      {"speed_weighting", kSpeedWeighting},
  };
  if (const auto paper = paper_reference(o.agent, r.agent_name, o.actuator, r.perturbations);
      paper && r.perturbations == "none")
    summary["paper"] = {{"row", paper->row}, {"ael", paper->ael}, {"aer", paper->aer}, {"speed_hz", paper->speed_hz}};
  // Only when there are any, so the summaries of fitting agents read as before.
  if (!r.allowed_mismatches.empty()) summary["allowed_mismatches"] = r.allowed_mismatches;
  return summary;
}

void write_eval_summary(const EvalResult& result, const std::filesystem::path& path) {
  write_file_atomically(path, eval_summary_json(result).dump(2) + "\n");
}

void write_eval_report(const EvalResult& r, const std::filesystem::path& path) {
  const EvalOptions& o = r.options;
  const Aggregate all = aggregate(r.rows);
  const SceneSpec base = load_scene(o.scene);
  std::ostringstream md;
  md << "# Evaluation: " << r.agent_name << ", " << o.actuator << " actuation, perturbations " << r.perturbations
     << "\n\n";
  if (r.interrupted)
    md << "**Interrupted**: " << r.rows.size() << " of " << r.planned_episodes << " episodes finished.\n\n";
  md << "- Protocol: one-shot, " << (o.targets.empty() ? o.split + " split" : "targets " + o.targets) << ", "
     << o.repeats << " repeats per target, episode seeds fixed from base seed " << o.seed << " ("
     << r.rows.size() << " episodes).\n"
     << "- Reward: " << reward_description(base.episode) << ".\n"
     << "- AEL is the mean number of steps per episode; AER the mean episode return; speed is the agent's "
        "decisions per second (Agent::act only), measured apart from the simulator's steps per second.\n\n";

  md << "## Result in the shape of paper Table " << (r.perturbations == "none" ? "2" : "3") << "\n\n"
     << "| agent | input | output | perturbations | AEL | AER | decisions/s | env steps/s | paper AEL | paper AER | paper speed |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  const std::optional<PaperFigure> paper = paper_reference(o.agent, r.agent_name, o.actuator, r.perturbations);
  md << "| " << r.agent_name << " | RGB-D | " << o.actuator << " | " << r.perturbations << " | "
     << markdown_number(all.ael) << " ± " << markdown_number(all.ael_std, 1) << " | " << markdown_number(all.aer)
     << " ± " << markdown_number(all.aer_std, 1) << " | " << markdown_number(all.decisions_per_s, 0) << " | "
     << markdown_number(all.env_steps_per_s, 0) << " | " << (paper ? markdown_number(paper->ael) : "-") << " | "
     << (paper ? markdown_number(paper->aer) : "-") << " | "
     << (paper && paper->speed_hz > 0 ? markdown_number(paper->speed_hz) : "-") << " |\n\n";
  if (paper) md << "Paper reference row: " << paper->row << ".\n\n";
  md << "The paper's PBVS AER values exceed AEL x 1, which its stated reward cannot produce; compare orderings "
        "rather than absolute returns.\n\n";

  // The fuel columns only for results that carry them (older results report as before).
  const int columns = 6 + (all.fuel_known ? 2 : 0) + (all.pointing_known ? 1 : 0);
  md << "## Per target\n\n| target | episodes | AEL | AER | truncated share | collisions (steps) |"
     << (all.fuel_known ? " delta-v (m/s) | propellant (kg) |" : "") << (all.pointing_known ? " pointing error (deg) |" : "")
     << "\n|";
  for (int c = 0; c < columns; ++c) md << "---|";
  md << "\n";
  std::map<std::string, int> collisions;
  for (const EpisodeRow& row : r.rows) collisions[row.target] += row.collisions;
  for (const auto& [target, a] : aggregate_by_target(r.rows)) {
    md << "| " << target << " | " << a.episodes << " | " << markdown_number(a.ael) << " | " << markdown_number(a.aer)
       << " | " << markdown_number(a.truncated_share) << " | " << collisions[target] << " |";
    if (all.fuel_known) md << " " << markdown_number(a.delta_v_mps, 3) << " | " << markdown_number(a.propellant_kg, 4) << " |";
    if (all.pointing_known) md << " " << markdown_number(a.pointing_error_deg, 2) << " |";
    md << "\n";
  }
  if (all.pointing_known)
    md << "\nPointing error: the mean over an episode's steps of the angle between the optical axis and the line of "
          "sight to the target's centre (docs/orbit.md, \"Pointing\"); the camera turns only when chaser.attitude is "
       << (base.chaser.attitude == AttitudeMode::Controlled ? "controlled, as here" : "controlled (here: fixed)") << ".\n";
  if (all.fuel_known)
    md << "\nMean delta-v and propellant per episode (rocket equation, Isp " << markdown_number(base.chaser.isp_s, 0)
       << " s, chaser " << markdown_number(base.chaser.mass_kg, 1) << " kg).\n";
  write_actions_section(md, r.rows);
  md << "\n## Figures\n\n![tracking error](tracking_error.png)\n\n![trajectories](trajectories.png)\n\n"
        "![AEL per target](ael_by_target.png)\n\n![frames of the first episode](frames.png)\n";
  write_file_atomically(path, md.str());
}

}  // namespace avt
