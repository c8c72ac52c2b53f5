#pragma once
// Trainings an experiment needs before it can evaluate (paper Tables 5 and 6): each job is an
// `avt train` run in OUT/train_ID, and a run's agent "dqn:@ID" means the model that job chose
// on validation, by the rule that chose the shipped model. A job
// that already finished is reused; one that was interrupted resumes from its checkpoint.
#include <filesystem>
#include <string>
#include <vector>

#include "app/train/train_options.h"
#include "engine/io/json_reader.h"

namespace avt {

struct TrainingJob {
  std::string id;        // referenced by agents as dqn:@ID
  TrainOptions options;  // the training it runs (out = OUT/train_ID)
};

// The optional "train" array of an experiment file: objects with "id" and any of "net",
// "input", "targets", "reward", "episodes", "quick_episodes", "eps_decay", "wall_budget_min"
// (min), "threads", "seed", as `avt train` takes them. --quick uses quick_episodes, a
// 2,000-experience warm-up, 300-step episodes and no wall budget.
std::vector<TrainingJob> read_training_jobs(JsonReader& experiment, const std::filesystem::path& out, bool quick);

// Whether the job's model is trained: its summary.json says it reached its episode count or
// its wall budget, and was not interrupted.
bool training_finished(const TrainingJob& job);

// Trains every job not yet finished; false when interrupted.
bool run_training_jobs(const std::vector<TrainingJob>& jobs);

// "dqn:@ID" -> "dqn:OUT/train_ID/model_selected.avtdqn" (model.avtdqn for a job that never
// validates, as --quick's do); other specs unchanged. InputError naming
// `file` for an unknown ID.
std::string resolve_trained_agent(const std::string& spec, const std::vector<TrainingJob>& jobs, const std::string& file);

}  // namespace avt
