#include "app/experiment/experiment_plan.h"

#include <algorithm>
#include <cstdio>

#include "engine/io/input_error.h"
#include "engine/io/json_reader.h"

namespace avt {

std::filesystem::path experiment_out(const ExperimentOptions& o) {
  if (!o.out.empty()) return o.out;
  return std::filesystem::path("out/experiments") / (o.name + (o.quick ? "_quick" : ""));
}

namespace {

// The experiment file NAME.json, or an InputError listing the experiments the folder has.
std::filesystem::path experiment_file(const ExperimentOptions& o) {
  const std::filesystem::path file = std::filesystem::path(o.folder) / (o.name + ".json");
  if (std::filesystem::exists(file)) return file;
  std::string known;
  if (std::filesystem::is_directory(o.folder))
    for (const auto& entry : std::filesystem::directory_iterator(o.folder))
      if (entry.path().extension() == ".json" && entry.path().stem() != "base")
        known += (known.empty() ? "" : ", ") + entry.path().stem().string();
  throw InputError("command line", "experiment", "unknown experiment \"" + o.name + "\" (known: " + known + ")");
}

// The file-wide settings every run starts from.
struct RunDefaults {
  std::string split = "eval";
  std::string scene = "scenes/experiments/base.json";
  int repeats = 20, quick_repeats = 2, quick_max_steps = 300;
  std::string quick_targets;  // comma list flown under --quick instead of the split ("" : the split)
};

// One element of "runs": its evaluation, folder (numbered `index`) and the training it needs.
ExperimentRow read_row(JsonReader& run, const RunDefaults& d, const ExperimentOptions& o,
                       const std::filesystem::path& out, const Experiment& experiment, int index) {
  ExperimentRow row;
  run.string("label", row.label);
  // A run may fly its own scene (a lighting condition, say); the condition names it in the table.
  std::string run_scene = d.scene;
  run.string("scene", run_scene);
  run.string("condition", row.condition);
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
  int run_repeats = d.repeats;
  run.integer("repeats", run_repeats, 1, 100000);
  run.reject_unknown_keys();
  row.eval.split = d.split;
  row.eval.scene = run_scene;
  row.eval.repeats = o.quick ? std::min(d.quick_repeats, run_repeats) : run_repeats;
  if (o.max_repeats > 0) row.eval.repeats = std::min(row.eval.repeats, o.max_repeats);
  row.eval.max_steps = o.quick ? d.quick_max_steps : 0;
  if (o.quick) row.eval.targets = d.quick_targets;
  // The paper's figures are for its own scene: a row flying another (a lighting condition) has none.
  row.own_scene = run_scene != d.scene;
  char prefix[32];
  std::snprintf(prefix, sizeof prefix, "%02d_", index);
  std::string slug = row.eval.agent + "_" + row.eval.actuator + "_" + row.eval.perturb +
                     (row.condition.empty() ? "" : "_" + row.condition);
  for (char& c : slug)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  row.folder = prefix + slug;
  row.eval.out = (out / row.folder).string();
  if (row.eval.agent.rfind("dqn:@", 0) == 0) row.training = row.eval.agent.substr(5);
  row.eval.agent = resolve_trained_agent(row.eval.agent, experiment.training, experiment.file.string());
  return row;
}

// Work units, numbered within each row group so every shard deal is the same whichever
// groups one invocation runs: an evaluation has targets x repeats, a study one.
void number_work_units(Experiment& experiment) {
  for (const std::string& group : row_groups(experiment)) {
    long next = 0;
    for (ExperimentRow& row : experiment.rows) {
      if (row_group(row) != group) continue;
      row.unit_offset = next;
      row.units = row.study.empty() ? static_cast<long>(evaluation_targets(row.eval).size()) * row.eval.repeats : 1;
      next += row.units;
    }
  }
}

// A digest of everything the rows' results depend on, for shard markers.
std::string fingerprint(const ExperimentOptions& o, const Experiment& experiment, const std::string& scene) {
  nlohmann::json inputs = {{"name", o.name}, {"file", stable_digest(file_bytes(experiment.file))},
                           {"scene", stable_digest(file_bytes(scene))}, {"quick", o.quick},
                           {"max_repeats", o.max_repeats}};
  // Runs with their own scenes: their digests too (the base scene's key stays as it was, so
  // the fingerprints of existing experiments, and their shard markers, are unchanged).
  for (const ExperimentRow& row : experiment.rows)
    if (row.eval.scene != scene) inputs["run_scenes"][row.folder] = stable_digest(file_bytes(row.eval.scene));
  return stable_digest(inputs.dump());
}

}  // namespace

Experiment load_experiment(const ExperimentOptions& o, const std::filesystem::path& out) {
  const std::filesystem::path file = experiment_file(o);
  const nlohmann::json document = read_json_file(file, "experiment file");  // JsonReader keeps a reference
  JsonReader in(document, file.string(), "$");
  Experiment experiment;
  experiment.file = file;
  std::string name;
  RunDefaults d;
  in.string("name", name);
  in.string("title", experiment.title);
  in.string("split", d.split);
  in.string("scene", d.scene);
  in.integer("repeats", d.repeats, 1, 100000);
  in.integer("quick_repeats", d.quick_repeats, 1, 100000);
  in.integer("quick_max_steps", d.quick_max_steps, 1, 1000000);
  in.string("quick_targets", d.quick_targets);
  in.boolean("per_target", experiment.per_target);
  if (in.object("paper_per_target")) experiment.paper_per_target = document.at("paper_per_target");
  experiment.training = read_training_jobs(in, out, o.quick);
  int index = 0;
  for (const auto& [element, path] : in.array("runs")) {
    JsonReader run(*element, file.string(), path);
    experiment.rows.push_back(read_row(run, d, o, out, experiment, index++));
  }
  in.reject_unknown_keys();
  if (experiment.rows.empty()) throw InputError(file.string(), "$.runs", "needs at least one run");
  number_work_units(experiment);
  experiment.fingerprint = fingerprint(o, experiment, d.scene);
  return experiment;
}

std::string row_group(const ExperimentRow& row) { return row.training.empty() ? kUntrainedGroup : row.training; }

std::vector<std::string> row_groups(const Experiment& experiment) {
  std::vector<std::string> groups;
  const auto has_rows = [&](const std::string& group) {
    return std::any_of(experiment.rows.begin(), experiment.rows.end(),
                       [&](const ExperimentRow& row) { return row_group(row) == group; });
  };
  if (has_rows(kUntrainedGroup)) groups.push_back(kUntrainedGroup);
  for (const TrainingJob& job : experiment.training)
    if (has_rows(job.id)) groups.push_back(job.id);
  return groups;
}

const TrainingJob& training_job(const Experiment& experiment, const std::string& id, const std::string& flag) {
  std::string known;
  for (const TrainingJob& job : experiment.training) {
    if (job.id == id) return job;
    known += (known.empty() ? "" : ", ") + job.id;
  }
  throw InputError("command line", flag, "names no training job of " + experiment.file.string() + " (\"" + id +
                                             "\"; jobs: " + (known.empty() ? "none" : known) + ")");
}

long owned_units(const ExperimentRow& row, const ShardSpec& shard) {
  long owned = 0;
  for (long unit = row.unit_offset; unit < row.unit_offset + row.units; ++unit) owned += shard.owns(unit);
  return owned;
}

}  // namespace avt
