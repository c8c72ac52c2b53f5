#include "app/eval/experiment.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli/interrupt.h"
#include "app/eval/evaluation.h"
#include "app/eval/paper_reference.h"
#include "app/eval/perturbation_list.h"
#include "app/report/eval_report.h"
#include "app/study/motion_study.h"
#include "app/train/training_jobs.h"
#include "engine/io/atomic_file.h"
#include "engine/io/input_error.h"
#include "engine/io/json_reader.h"
#include "engine/scene/scene_json.h"

namespace avt {

namespace {

struct ExperimentRow {
  std::string label;             // row name in the table
  EvalOptions eval;              // the evaluation it runs
  std::string study;             // "" (evaluation) or "motion" (paper Fig. 16, same agent and targets)
  std::optional<PaperFigure> paper;  // the file's paper_ael/paper_aer, else the built-in tables
};

struct Experiment {
  std::string title;
  std::vector<ExperimentRow> rows;
  std::vector<TrainingJob> training;  // trainings the rows' dqn:@ID agents need (Tables 5, 6)
  bool per_target = false;            // report each target's AEL/AER too (Table 5)
  nlohmann::json paper_per_target = nlohmann::json::object();  // {row label: {target: [AEL, AER]}} from the file, for those tables
};

Experiment load_experiment(const ExperimentOptions& o, const std::filesystem::path& out) {
  const std::filesystem::path file = std::filesystem::path(o.folder) / (o.name + ".json");
  if (!std::filesystem::exists(file)) {
    std::string known;
    for (const auto& entry : std::filesystem::directory_iterator(o.folder))
      if (entry.path().extension() == ".json" && entry.path().stem() != "base")
        known += (known.empty() ? "" : ", ") + entry.path().stem().string();
    throw InputError("command line", "experiment", "unknown experiment \"" + o.name + "\" (known: " + known + ")");
  }
  const nlohmann::json document = read_json_file(file, "experiment file");  // JsonReader keeps a reference
  JsonReader in(document, file.string(), "$");
  Experiment experiment;
  std::string name, split = "eval", scene = "scenes/experiments/base.json";
  int repeats = 20, quick_repeats = 2, quick_max_steps = 300;
  in.string("name", name);
  in.string("title", experiment.title);
  in.string("split", split);
  in.string("scene", scene);
  in.integer("repeats", repeats, 1, 100000);
  in.integer("quick_repeats", quick_repeats, 1, 100000);
  in.integer("quick_max_steps", quick_max_steps, 1, 1000000);
  in.boolean("per_target", experiment.per_target);
  if (in.object("paper_per_target")) experiment.paper_per_target = document.at("paper_per_target");
  experiment.training = read_training_jobs(in, out, o.quick);
  int index = 0;
  for (const auto& [element, path] : in.array("runs")) {
    JsonReader run(*element, file.string(), path);
    ExperimentRow row;
    run.string("label", row.label);
    run.string("agent", row.eval.agent);
    run.string("actuator", row.eval.actuator);
    run.string("perturb", row.eval.perturb);
    run.string("study", row.study);
    if (!row.study.empty() && row.study != "motion") run.fail("study", "must be \"motion\" when given");
    if (run.has("paper_ael") || run.has("paper_aer")) {
      row.paper = PaperFigure{row.label, 0, 0, 0};
      run.number("paper_ael", row.paper->ael, 0, 1e6);
      run.number("paper_aer", row.paper->aer, -1e9, 1e9);
    }
    // A slow agent (CSRT at ~40 decisions/s) may run fewer repeats; the report says how many.
    int run_repeats = repeats;
    run.integer("repeats", run_repeats, 1, 100000);
    run.reject_unknown_keys();
    row.eval.split = split;
    row.eval.scene = scene;
    row.eval.repeats = o.quick ? std::min(quick_repeats, run_repeats) : run_repeats;
    if (o.max_repeats > 0) row.eval.repeats = std::min(row.eval.repeats, o.max_repeats);
    row.eval.max_steps = o.quick ? quick_max_steps : 0;
    char folder[32];
    std::snprintf(folder, sizeof folder, "%02d_", index++);
    std::string slug = row.eval.agent + "_" + row.eval.actuator + "_" + row.eval.perturb;
    for (char& c : slug)
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    row.eval.out = (out / (folder + slug)).string();
    row.eval.agent = resolve_trained_agent(row.eval.agent, experiment.training, file.string());
    experiment.rows.push_back(row);
  }
  in.reject_unknown_keys();
  if (experiment.rows.empty()) throw InputError(file.string(), "$.runs", "needs at least one run");
  return experiment;
}

// A row already finished with the same settings is reused, so an interrupted experiment resumes.
std::optional<nlohmann::json> finished_summary(const EvalOptions& eval) {
  const std::filesystem::path path = std::filesystem::path(eval.out) / "summary.json";
  if (!std::filesystem::exists(path)) return std::nullopt;
  try {
    nlohmann::json summary = nlohmann::json::parse(std::ifstream(path));
    if (summary.at("interrupted").get<bool>() || summary.at("repeats").get<int>() != eval.repeats) return std::nullopt;
    // An older summary averaged per-episode speeds; its episodes give the current figures.
    if (!summary.contains("speed_weighting") && summary.contains("overall")) {
      rescore_summary(summary, read_results_csv(std::filesystem::path(eval.out) / "results.csv"));
      write_file_atomically(path, summary.dump(2) + "\n");
    }
    return summary;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// A Fig. 16 row: the motion-pattern study of the row's agent on the row's split.
nlohmann::json run_motion_row(const ExperimentRow& row, bool quick) {
  MotionStudyOptions m;
  m.agent = row.eval.agent;
  m.targets = row.eval.split;
  m.actuator = row.eval.actuator;
  m.scene = row.eval.scene;
  m.out = row.eval.out;
  m.quick = quick;
  return motion_summary_json(run_motion_study(m), m);
}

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
    for (const char* pattern : {"left", "right", "up", "down", "forward", "backward"})
      md << " | " << markdown_number(s.at("agreement_per_pattern").at(pattern));
    md << " | " << markdown_number(s.at("agreement")) << " |\n";
  }
  md << "\nAgreement: share of the chosen actions whose translation has a positive component along the "
        "target's motion relative to the (held) chaser; action 0 never agrees. Each row's folder holds "
        "motion_actions.csv, motion_agreement.csv and the figures actions_by_pattern.png, agreement.png.\n";
}

void write_experiment_report(const ExperimentOptions& o, const Experiment& experiment,
                             const std::vector<nlohmann::json>& summaries, const std::filesystem::path& out) {
  const SceneSpec base = load_scene(experiment.rows.front().eval.scene);
  std::ostringstream md;
  md << "# " << experiment.title << (o.quick ? " (quick)" : "") << "\n\n"
     << "- Command: `avt experiment " << o.name << (o.quick ? " --quick" : "")
     << (o.max_repeats > 0 ? " --max-repeats " + std::to_string(o.max_repeats) : "") << "`\n"
     << "- Protocol: one-shot, " << experiment.rows.front().eval.split
     << " split, fixed seeds; repeats per target as in the episodes column (targets x repeats).\n"
     << "- Reward: " << reward_description(base.episode) << ".\n\n";
  const bool motion_only = std::all_of(experiment.rows.begin(), experiment.rows.end(),
                                       [](const ExperimentRow& r) { return r.study == "motion"; });
  if (motion_only) {
    write_motion_rows(md, experiment, summaries);
  } else {
    md << "| row | actuator | perturbations | episodes | AEL | AER | decisions/s | env steps/s | paper AEL | paper AER |\n"
       << "|---|---|---|---|---|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < summaries.size(); ++i) {
      const ExperimentRow& row = experiment.rows[i];
      if (row.study == "motion") continue;
      const nlohmann::json& s = summaries[i];
      const nlohmann::json& a = s.at("overall");
      const std::string perturbations = s.at("perturbations");
      const std::optional<PaperFigure> paper =
          row.paper ? row.paper
                    : paper_reference(row.eval.agent, s.value("agent_name", ""), row.eval.actuator, perturbations);
      md << "| " << row.label << " | " << row.eval.actuator << " | " << perturbations << " | "
         << a.at("episodes").get<int>() << " | " << markdown_number(a.at("ael")) << " | "
         << markdown_number(a.at("aer")) << " | " << markdown_number(a.at("decisions_per_s"), 0) << " | "
         << markdown_number(a.at("env_steps_per_s"), 0) << " | " << (paper ? markdown_number(paper->ael) : "-")
         << " | " << (paper ? markdown_number(paper->aer) : "-") << " |\n";
    }
    for (std::size_t i = 0; experiment.per_target && i < summaries.size(); ++i)
      if (experiment.rows[i].study.empty())
        write_per_target(md, experiment.rows[i], summaries[i], experiment.paper_per_target);
    md << "\nPaper references: Table 2 rows for Random and PBVS (KCF); PBVS rows of other trackers and all "
          "Table 3 rows are set beside the paper's PBVS (SiamRPN) figures, the nearest it publishes; rows of "
          "trained agents carry the figures their experiment file gives. The paper's PBVS AER values exceed "
          "AEL x 1, which its stated reward cannot give: compare orderings. The oracle reads the true p_C_T and "
          "is an upper bound, not a baseline.\n\nEach row's folder holds its results.csv, summary.json, "
          "report.md and figures.\n";
  }
  write_file_atomically(out / "report.md", md.str());
  write_file_atomically(out / "summary.json", nlohmann::json{{"experiment", o.name}, {"quick", o.quick},
                                                             {"rows", summaries}}.dump(2) + "\n");
}

}  // namespace

void add_experiment_command(CLI::App& app, ExperimentOptions& o) {
  CLI::App* experiment = app.add_subcommand("experiment", "Rerun a paper experiment: table2, table3, ...");
  experiment->add_option("name", o.name, "Experiment name (scenes/experiments/NAME.json)")->required();
  experiment->add_option("--out", o.out, "Output folder (default out/experiments/NAME)");
  experiment->add_option("--folder", o.folder, "Folder of experiment files")->capture_default_str();
  experiment->add_flag("--quick", o.quick, "Fewer repeats and shorter episodes, to check the plumbing in minutes");
  experiment->add_flag("--fresh", o.fresh, "Rerun rows that already finished instead of reusing them");
  experiment->add_option("--max-repeats", o.max_repeats, "Cap every row's repeats (a shorter, still full-length run)")
      ->check(CLI::Range(1, 100000));
}

int experiment_command(const ExperimentOptions& o) {
  const std::filesystem::path out = o.out.empty() ? std::filesystem::path("out/experiments") /
                                                        (o.name + (o.quick ? "_quick" : ""))
                                                  : std::filesystem::path(o.out);
  const Experiment experiment = load_experiment(o, out);
  std::filesystem::create_directories(out);
  install_interrupt_handler();
  std::vector<nlohmann::json> summaries;
  if (!run_training_jobs(experiment.training)) return 130;
  for (std::size_t i = 0; i < experiment.rows.size() && !interrupted(); ++i) {
    const ExperimentRow& row = experiment.rows[i];
    std::fprintf(stderr, "[%zu/%zu] %s, %s, %s\n", i + 1, experiment.rows.size(), row.label.c_str(),
                 row.eval.actuator.c_str(), row.eval.perturb.c_str());
    if (auto done = o.fresh ? std::nullopt : finished_summary(row.eval)) {
      std::fprintf(stderr, "  reusing %s\n", row.eval.out.c_str());
      summaries.push_back(*done);
      continue;
    }
    if (row.study == "motion") {
      summaries.push_back(run_motion_row(row, o.quick));
      continue;
    }
    const EvalResult result = run_evaluation(row.eval);
    if (result.interrupted) break;
    summaries.push_back(eval_summary_json(result));
  }
  if (!summaries.empty()) write_experiment_report(o, experiment, summaries, out);
  std::printf("%s: %zu of %zu rows -> %s\n", o.name.c_str(), summaries.size(), experiment.rows.size(),
              (out / "report.md").string().c_str());
  return interrupted() ? 130 : 0;
}

}  // namespace avt
