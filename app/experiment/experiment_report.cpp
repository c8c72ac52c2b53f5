#include "app/experiment/experiment_report.h"

#include <algorithm>
#include <sstream>

#include "app/eval/eval_report.h"
#include "engine/io/atomic_file.h"
#include "engine/scene/scene_json.h"

namespace avt {

namespace {

// Table 5's per-target rows: each evaluation's AEL and AER per target (paper figures from the file).
void write_per_target(std::ostringstream& md, const ExperimentRow& row, const nlohmann::json& summary,
                      const nlohmann::json& paper_per_target) {
  md << "\n### " << row.label << " per target\n\n| target | episodes | AEL | AER | paper AEL | paper AER |\n"
     << "|---|---|---|---|---|---|\n";
  for (const auto& [target, a] : summary.at("per_target").items()) {
    const nlohmann::json paper = paper_per_target.value(row.label, nlohmann::json::object()).value(target, nlohmann::json());
    md << "| " << target << " | " << a.at("episodes").get<int>() << " | " << markdown_number(a.at("ael")) << " | "
       << markdown_number(a.at("aer")) << " | " << (paper.is_array() ? markdown_number(paper[0]) : "-") << " | "
       << (paper.is_array() ? markdown_number(paper[1]) : "-") << " |\n";
  }
}

// Fig. 16 rows: agreement of the chosen actions with each motion pattern.
void write_motion_rows(std::ostringstream& md, const Experiment& experiment, const std::vector<nlohmann::json>& summaries) {
  md << "| row | agent | left | right | up | down | forward | backward | overall |\n|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < summaries.size(); ++i) {
    if (experiment.rows[i].study != "motion") continue;
    const nlohmann::json& s = summaries[i];
    md << "| " << experiment.rows[i].label << " | " << s.at("agent_name").get<std::string>();
    // Each score beside its chance level (a uniform choice on the same decisions).
    const nlohmann::json chance = s.value("chance_per_pattern", nlohmann::json::object());
    const auto cell = [](const nlohmann::json& score, const nlohmann::json& level) {
      return markdown_number(score) + (level.is_number() ? " (" + markdown_number(level) + ")" : "");
    };
    for (const char* pattern : {"left", "right", "up", "down", "forward", "backward"})
      md << " | " << cell(s.at("agreement_per_pattern").at(pattern), chance.value(pattern, nlohmann::json()));
    md << " | " << cell(s.at("agreement"), s.value("chance", nlohmann::json())) << " |\n";
  }
  md << "\nAgreement: share of the decisions that translate the chaser along the target's motion relative "
        "to the (held) chaser, or that hold (action 0) while the target is within one action step (0.5 m) of "
        "r*. In brackets, the chance level: what a uniform choice among the 11 actions scores on the same "
        "decisions (3/11 for lateral patterns, 1/11 for forward and backward, +1/11 while holding counts). "
        "Each row's folder holds motion_actions.csv, motion_agreement.csv and the figures "
        "actions_by_pattern.png, agreement.png.\n";
}

// One frame strip per condition (each condition's first row's first episode), so a reader sees
// what the trackers saw under each sky.
void write_condition_strips(std::ostringstream& md, const Experiment& experiment) {
  std::vector<std::string> shown;
  for (const ExperimentRow& row : experiment.rows) {
    if (row.condition.empty() || row.study == "motion") continue;
    if (std::find(shown.begin(), shown.end(), row.condition) != shown.end()) continue;
    if (shown.empty()) md << "\n## Frames per condition\n\nThe first episode of each condition's first row (" << row.label << ").\n";
    shown.push_back(row.condition);
    md << "\n**" << row.condition << "** (" << row.label << ")\n\n![" << row.condition << "](" << row.folder
       << "/frames.png)\n";
  }
}

}  // namespace

void write_experiment_report(const ExperimentOptions& o, const Experiment& experiment,
                             const std::vector<nlohmann::json>& summaries, const std::filesystem::path& out,
                             const nlohmann::json& shards) {
  const SceneSpec base = load_scene(experiment.rows.front().eval.scene);
  std::ostringstream md;
  md << "# " << experiment.title << (o.quick ? " (quick)" : "") << "\n\n"
     << "- Command: `avt experiment " << o.name << (o.quick ? " --quick" : "")
     << (o.max_repeats > 0 ? " --max-repeats " + std::to_string(o.max_repeats) : "") << "`\n"
     << (shards.is_array() ? "- Run as " + std::to_string(shards.size()) +
                                 " shards and merged; each shard's wall time and speeds are in summary.json.\n"
                           : "")
     << "- Protocol: one-shot, " << experiment.rows.front().eval.split
     << " split, fixed seeds; repeats per target as in the episodes column (targets x repeats).\n"
     << "- Reward: " << reward_description(base.episode) << ".\n";
  // A partial merge says what is missing before any figure.
  if (!experiment.unfinished.empty()) {
    md << "- **Partial:** " << experiment.rows.size() << " of " << experiment.rows.size() + experiment.unfinished.size()
       << " rows finished in every shard; not yet finished:";
    for (const std::string& row : experiment.unfinished) md << (&row == &experiment.unfinished.front() ? " " : "; ") << row;
    md << ". Resume the shards and merge again for the whole table.\n";
  }
  md << "\n";
  const bool motion_only = std::all_of(experiment.rows.begin(), experiment.rows.end(),
                                       [](const ExperimentRow& r) { return r.study == "motion"; });
  if (motion_only) {
    write_motion_rows(md, experiment, summaries);
  } else {
    const bool has_conditions = std::any_of(experiment.rows.begin(), experiment.rows.end(),
                                            [](const ExperimentRow& r) { return !r.condition.empty(); });
    // Delta-v and propellant only when every row's results carry them: reports of results
    // written before those columns (the committed tables) stay as they were.
    bool fuel = true;
    for (std::size_t i = 0; i < summaries.size(); ++i)
      if (experiment.rows[i].study.empty()) fuel = fuel && summaries[i].at("overall").contains("delta_v_mps");
    md << "| row | actuator | " << (has_conditions ? "condition" : "perturbations")
       << " | episodes | AEL | AER | decisions/s | env steps/s | paper AEL | paper AER |"
       << (fuel ? " delta-v (m/s) | propellant (kg) |\n" : "\n")
       << "|---|---|---|---|---|---|---|---|---|---|" << (fuel ? "---|---|\n" : "\n");
    for (std::size_t i = 0; i < summaries.size(); ++i) {
      const ExperimentRow& row = experiment.rows[i];
      if (row.study == "motion") continue;
      const nlohmann::json& s = summaries[i];
      const nlohmann::json& a = s.at("overall");
      const std::string perturbations = s.at("perturbations");
      const std::string condition = row.condition.empty() ? perturbations : row.condition + ", " + perturbations;
      // The built-in paper figures hold only for the paper's scene, not for a row's own scene.
      const std::optional<PaperFigure> paper =
          row.paper       ? row.paper
          : row.own_scene ? std::nullopt
                          : paper_reference(row.eval.agent, s.value("agent_name", ""), row.eval.actuator, perturbations);
      md << "| " << row.label << " | " << row.eval.actuator << " | " << condition << " | "
         << a.at("episodes").get<int>() << " | " << markdown_number(a.at("ael")) << " | "
         << markdown_number(a.at("aer")) << " | " << markdown_number(a.at("decisions_per_s"), 0) << " | "
         << markdown_number(a.at("env_steps_per_s"), 0) << " | " << (paper ? markdown_number(paper->ael) : "-")
         << " | " << (paper ? markdown_number(paper->aer) : "-") << " |";
      if (fuel)
        md << " " << markdown_number(a.at("delta_v_mps"), 3) << " | " << markdown_number(a.at("propellant_kg"), 4) << " |";
      md << "\n";
    }
    if (fuel)
      md << "\nDelta-v and propellant: means per episode, the chaser's spend (docs/orbit.md; rocket equation with "
            "the scene's chaser.isp_s, "
         << markdown_number(base.chaser.isp_s, 0) << " s).\n";
    for (std::size_t i = 0; experiment.per_target && i < summaries.size(); ++i)
      if (experiment.rows[i].study.empty())
        write_per_target(md, experiment.rows[i], summaries[i], experiment.paper_per_target);
    write_condition_strips(md, experiment);
    md << "\nPaper references: Table 2 rows for Random and PBVS (KCF); PBVS rows of other trackers and all "
          "Table 3 rows are set beside the paper's PBVS (SiamRPN) figures, the nearest it publishes; rows of "
          "trained agents carry the figures their experiment file gives. The paper's PBVS AER values exceed "
          "AEL x 1, which its stated reward cannot give: compare orderings. The oracle reads the true p_C_T and "
          "is an upper bound, not a baseline.\n\nEach row's folder holds its results.csv, summary.json, "
          "report.md and figures.\n";
  }
  write_file_atomically(out / "report.md", md.str());
  nlohmann::json summary = {{"experiment", o.name}, {"quick", o.quick}, {"rows", summaries}};
  if (!experiment.unfinished.empty()) summary["unfinished_rows"] = experiment.unfinished;
  if (!shards.is_null()) summary["shards"] = shards;
  write_file_atomically(out / "summary.json", summary.dump(2) + "\n");
}

}  // namespace avt
