#include "app/train/training_jobs.h"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/common/interrupt.h"
#include "app/train/trainer.h"
#include "engine/io/input_error.h"

namespace avt {

namespace {

constexpr int kQuickInitialExperiences = 2000;
constexpr int kQuickMaxSteps = 300;
constexpr int kQuickEvalEvery = 0;  // the experiment's own evaluation follows

}  // namespace

// A run ends at its episode count or, with a wall budget, when the budget stops it; a killed
// run's summary says "interrupted" and it resumes instead.
bool training_finished(const TrainingJob& job) {
  const std::filesystem::path summary = std::filesystem::path(job.options.out) / "summary.json";
  if (!std::filesystem::exists(summary)) return false;
  try {
    const nlohmann::json s = nlohmann::json::parse(std::ifstream(summary));
    if (s.at("interrupted").get<bool>()) return false;
    return s.at("episodes_done").get<int>() >= job.options.episodes || s.value("stopped_by_wall_budget", false);
  } catch (const std::exception&) {
    return false;
  }
}

std::vector<TrainingJob> read_training_jobs(JsonReader& experiment, const std::filesystem::path& out, bool quick) {
  std::vector<TrainingJob> jobs;
  for (const auto& [element, path] : experiment.array("train")) {
    JsonReader in(*element, experiment.file(), path);
    TrainingJob job;
    TrainOptions& t = job.options;
    int quick_episodes = 4;
    in.string("id", job.id);
    in.string("net", t.net);
    in.string("input", t.input);
    in.string("targets", t.targets);
    in.string("reward", t.reward);
    in.integer("episodes", t.episodes, 1, 1000000);
    in.integer("quick_episodes", quick_episodes, 1, 1000000);
    in.integer("eps_decay", t.epsilon_decay_episodes, 0, 1000000);
    in.number("wall_budget_min", t.wall_budget_min, 0, 1e6);
    in.integer("threads", t.threads, 0, 64);
    in.unsigned_integer("seed", t.seed);
    in.reject_unknown_keys();
    if (job.id.empty()) in.fail("id", "needs a name (agents refer to it as dqn:@ID)");
    if (quick) {
      t.episodes = quick_episodes;
      t.initial_experiences = kQuickInitialExperiences;
      t.max_steps = kQuickMaxSteps;
      t.eval_every = kQuickEvalEvery;
      t.wall_budget_min = 0;  // a quick job is bounded by its episodes
    }
    t.out = (out / ("train_" + job.id)).string();
    t.quiet = true;
    jobs.push_back(job);
  }
  return jobs;
}

bool run_training_jobs(const std::vector<TrainingJob>& jobs) {
  for (const TrainingJob& job : jobs) {
    if (interrupted()) return false;
    if (training_finished(job)) {
      std::fprintf(stderr, "  reusing training %s (%s)\n", job.id.c_str(), job.options.out.c_str());
      continue;
    }
    TrainOptions options = job.options;
    options.resume = std::filesystem::exists(std::filesystem::path(options.out) / "checkpoint.avtdqn");
    std::fprintf(stderr, "  training %s: %s%s\n", job.id.c_str(), train_command_line(options).c_str(),
                 options.resume ? " --resume" : "");
    if (train_dqn(options).interrupted) return false;
  }
  return true;
}

std::string resolve_trained_agent(const std::string& spec, const std::vector<TrainingJob>& jobs, const std::string& file) {
  const std::string prefix = "dqn:@";
  if (spec.rfind(prefix, 0) != 0) return spec;
  const std::string id = spec.substr(prefix.size());
  // The model chosen on validation, as the shipped model is. A finished run with validation on
  // always validates its last episode (trainer.cpp), so it has one; a job without validation
  // (the quick ones) has only its final model.
  for (const TrainingJob& job : jobs) {
    if (job.id != id) continue;
    const char* model = job.options.eval_every > 0 ? kSelectedModelFile : kFinalModelFile;
    return "dqn:" + (std::filesystem::path(job.options.out) / model).string();
  }
  throw InputError(file, "agent", "\"" + spec + "\" names no job of the experiment's \"train\" list");
}

}  // namespace avt
