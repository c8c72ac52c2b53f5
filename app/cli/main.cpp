// avt: the AVT Studio command line. Bad input -> message + exit 2; runtime failure -> exit 1.
#include <CLI/CLI.hpp>

#include "app/cli/bench_command.h"
#include "app/cli/run_command.h"
#include "app/cli/scene_command.h"
#include "app/cli/studio_launcher.h"
#include "app/common/command_line.h"
#include "app/eval/eval_command.h"
#include "app/experiment/experiment.h"
#include "app/study/study_command.h"
#include "app/train/train_command.h"
#include "engine/io/input_error.h"

int main(int argc, char** argv) {
  if (const int studio_failed = avt::launch_studio_if_asked(argc, argv); studio_failed >= 0) return studio_failed;
  CLI::App app{"AVT Studio: active visual tracking of non-cooperative space objects"};
  app.require_subcommand(1);
  avt::RunOptions run;
  avt::BenchOptions bench;
  avt::SceneOptions scene;
  avt::EvalCommandOptions eval;
  avt::ExperimentOptions experiment;
  avt::TrainOptions train;
  avt::StudyOptions study;
  avt::add_run_command(app, run);
  avt::add_bench_command(app, bench);
  avt::add_scene_command(app, scene);
  avt::add_eval_command(app, eval);
  avt::add_experiment_command(app, experiment);
  avt::add_train_command(app, train);
  avt::add_study_command(app, study);
  avt::add_studio_launcher(app);
  return avt::run_command_line(app, argc, argv, [&] {
    if (app.got_subcommand("run")) return avt::run_command(run);
    if (app.got_subcommand("bench")) return avt::bench_command(bench);
    if (app.got_subcommand("scene")) return avt::scene_command(scene);
    if (app.got_subcommand("eval")) return avt::eval_command(eval);
    if (app.got_subcommand("experiment")) return avt::experiment_command(experiment);
    if (app.got_subcommand("train")) return avt::train_command(train);
    if (app.got_subcommand("study")) return avt::study_command(app, study);
    return avt::kExitRuntimeFailure;
  });
}
