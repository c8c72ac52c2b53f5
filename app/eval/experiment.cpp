#include "app/eval/experiment.h"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli/interrupt.h"
#include "app/eval/evaluation.h"
#include "app/eval/paper_reference.h"
#include "app/eval/perturbation_list.h"
#include "app/report/eval_report.h"
#include "engine/io/atomic_file.h"
#include "engine/io/input_error.h"
#include "engine/io/json_reader.h"
#include "engine/scene/scene_json.h"

namespace avt {

namespace {

struct ExperimentRow {
  std::string label;             // row name in the table
  EvalOptions eval;              // the evaluation it runs
};

struct Experiment {
  std::string title;
  std::vector<ExperimentRow> rows;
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
  int index = 0;
  for (const auto& [element, path] : in.array("runs")) {
    JsonReader run(*element, file.string(), path);
    ExperimentRow row;
    run.string("label", row.label);
    run.string("agent", row.eval.agent);
    run.string("actuator", row.eval.actuator);
    run.string("perturb", row.eval.perturb);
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
    return summary;
  } catch (const std::exception&) {
    return std::nullopt;
  }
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
     << "- Reward: " << reward_description(base.episode) << ".\n\n"
     << "| row | actuator | perturbations | episodes | AEL | AER | decisions/s | env steps/s | paper AEL | paper AER |\n"
     << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < summaries.size(); ++i) {
    const ExperimentRow& row = experiment.rows[i];
    const nlohmann::json& s = summaries[i];
    const nlohmann::json& a = s.at("overall");
    const std::string perturbations = s.at("perturbations");
    const std::optional<PaperFigure> paper = perturbations == "none" ? paper_table2(row.eval.agent, row.eval.actuator)
                                                                     : paper_table3(perturbations);
    md << "| " << row.label << " | " << row.eval.actuator << " | " << perturbations << " | "
       << a.at("episodes").get<int>() << " | " << markdown_number(a.at("ael")) << " | "
       << markdown_number(a.at("aer")) << " | " << markdown_number(a.at("decisions_per_s"), 0) << " | "
       << markdown_number(a.at("env_steps_per_s"), 0) << " | " << (paper ? markdown_number(paper->ael) : "-")
       << " | " << (paper ? markdown_number(paper->aer) : "-") << " |\n";
  }
  md << "\nPaper references: Table 2 rows for Random and PBVS (KCF); PBVS rows of other trackers and all "
        "Table 3 rows are set beside the paper's PBVS (SiamRPN) figures, the nearest it publishes. The paper's "
        "PBVS AER values exceed AEL x 1, which its stated reward cannot give: compare orderings. The oracle "
        "reads the true p_C_T and is an upper bound, not a baseline.\n\nEach row's folder holds its "
        "results.csv, summary.json, report.md and figures.\n";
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
  for (std::size_t i = 0; i < experiment.rows.size() && !interrupted(); ++i) {
    const ExperimentRow& row = experiment.rows[i];
    std::fprintf(stderr, "[%zu/%zu] %s, %s, %s\n", i + 1, experiment.rows.size(), row.label.c_str(),
                 row.eval.actuator.c_str(), row.eval.perturb.c_str());
    if (auto done = o.fresh ? std::nullopt : finished_summary(row.eval)) {
      std::fprintf(stderr, "  reusing %s\n", row.eval.out.c_str());
      summaries.push_back(*done);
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
