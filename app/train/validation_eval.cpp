#include "app/train/validation_eval.h"

#include <sstream>

#include "app/eval/evaluation.h"
#include "engine/io/input_error.h"
#include "engine/io/target_library.h"

namespace avt {

namespace {
constexpr int kHeldOutRepeats = 20;  // the Table 2 protocol
}

std::string validation_targets(const std::string& spec) {
  const TargetLibrary& library = TargetLibrary::shipped();
  if (spec == "train") {
    std::string names;
    for (const LibraryEntry& entry : library.split("train")) names += (names.empty() ? "" : ",") + entry.name;
    return names;
  }
  std::stringstream list(spec);
  for (std::string name; std::getline(list, name, ',');) {
    const LibraryEntry* entry = library.find(name);
    if (!entry) throw InputError("command line", "--validate", "unknown model \"" + name + "\" (library: " + library.names() + ")");
    if (entry->split != "train")
      throw InputError("command line", "--validate",
                       "\"" + name + "\" is a held-out target: validation uses training targets only (or \"train\")");
  }
  return spec;
}

Aggregate evaluate_validation(const TrainOptions& o, const std::filesystem::path& model, const std::filesystem::path& out,
                              const std::string& agent_prefix) {
  EvalOptions eval;
  eval.agent = agent_prefix + model.string();
  eval.actuator = o.actuator;
  eval.targets = validation_targets(o.validate);
  eval.repeats = o.eval_repeats;
  eval.max_steps = o.eval_max_steps;
  eval.scene = o.scene;
  eval.out = out.string();
  eval.seed = kValidationSeedBase + o.seed;
  eval.plot_episodes = 1;
  eval.quiet = true;
  return aggregate(run_evaluation(eval).rows);
}

namespace {

// The one held-out run: 6 held-out targets x 20 repeats, base seed 0, full-length episodes.
Aggregate evaluate_held_out_once(const TrainOptions& o, const std::filesystem::path& model,
                                 const std::filesystem::path& out, const std::string& agent_prefix) {
  EvalOptions eval;
  eval.agent = agent_prefix + model.string();
  eval.actuator = o.actuator;
  eval.split = "eval";
  eval.repeats = kHeldOutRepeats;
  eval.scene = o.scene;
  eval.out = out.string();
  eval.seed = 0;
  eval.quiet = o.quiet;
  return aggregate(run_evaluation(eval).rows);
}

}  // namespace

nlohmann::json held_out_test_summary(const TrainOptions& o, bool interrupted, const std::filesystem::path& selected,
                                     const std::filesystem::path& out, const std::string& agent_prefix) {
  if (!o.test_selected || interrupted || !std::filesystem::exists(selected)) return nullptr;
  const Aggregate test = evaluate_held_out_once(o, selected, out, agent_prefix);
  return {{"model", selected.string()}, {"ael", test.ael}, {"aer", test.aer}, {"episodes", test.episodes},
          {"report", (out / "report.md").string()}};
}

bool better_validation(const Aggregate& a, const Aggregate& b) {
  return a.ael > b.ael || (a.ael == b.ael && a.aer > b.aer);
}

}  // namespace avt
