# One library per app folder. Dependencies point one way only (checked by the
# AppLayers.IncludeGraphHasNoCycle test, scripts/app_layers.sh):
#   common <- report <- eval <- train <- study <- experiment <- cli; study <- studio <- cli
# Only avt_studio links GLFW and ImGui; the headless libraries below never do.

# avt_app_library(NAME SOURCES ... LIBS ...): one folder's library, seen from the source root.
function(avt_app_library name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;LIBS")
  add_library(${name} ${arg_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${AVT_WARNINGS})
  target_link_libraries(${name} PUBLIC ${arg_LIBS})
  avt_unity_build(${name})
endfunction()

# app/common: what every command shares: the interrupt flag, progress lines, the trajectory
# log, video frames and the headless episode runner.
avt_app_library(avt_app_common
  SOURCES
    common/interrupt.cpp
    common/progress_line.cpp
    common/video_frame.cpp
    common/trajectory_log.cpp
    common/episode_runner.cpp
    common/action_statistics.cpp
    common/library_scene.cpp
    common/command_line.cpp
  LIBS avt_agents CLI11::CLI11)

# app/report: plots through gnuplot; the action histogram draws app/common's action statistics.
avt_app_library(avt_report SOURCES report/gnuplot.cpp report/action_histogram_plot.cpp LIBS avt_app_common)

# app/eval: `avt eval`, its metrics, shards, merges, reports and plots.
avt_app_library(avt_eval
  SOURCES
    eval/metrics.cpp
    eval/perturbation_list.cpp
    eval/paper_reference.cpp
    eval/shard.cpp
    eval/results_csv.cpp
    eval/episode_observer.cpp
    eval/evaluation.cpp
    eval/eval_plots.cpp
    eval/eval_report.cpp
    eval/eval_merge.cpp
    eval/eval_command.cpp
  LIBS avt_app_common avt_report CLI11::CLI11)

# app/train: `avt train`, DQN training over the environment; no LibTorch include here.
avt_app_library(avt_train
  SOURCES
    train/reward_variant.cpp
    train/training_scene.cpp
    train/training_conditions.cpp
    train/teacher_mix_agent.cpp
    train/epsilon_greedy_agent.cpp
    train/experience_recorder.cpp
    train/resumable_csv.cpp
    train/training_log.cpp
    train/validation_eval.cpp
    train/validation_selection.cpp
    train/training_plots.cpp
    train/training_schedule.cpp
    train/trainer.cpp
    train/privileged_state.cpp
    train/noisy_actor_agent.cpp
    train/rtd3_trainer.cpp
    train/train_command.cpp
    train/network_bench.cpp
    train/training_jobs.cpp
  LIBS avt_eval)

# app/study: `avt study qmap|motion`, what an agent learnt (paper §V-B).
avt_app_library(avt_study
  SOURCES
    study/gain_study.cpp
    study/held_chaser_agent.cpp
    study/motion_study.cpp
    study/qmap_study.cpp
    study/study_command.cpp
  LIBS avt_train)

# app/experiment: `avt experiment`, the paper's tables over eval, train and study, and Slurm.
avt_app_library(avt_experiment
  SOURCES
    experiment/experiment_plan.cpp
    experiment/experiment_report.cpp
    experiment/experiment_merge.cpp
    experiment/experiment_status.cpp
    experiment/slurm_plan.cpp
    experiment/experiment.cpp
  LIBS avt_study)

# app/cli: the `avt` commands of its own (run, bench, scene) and main, which wires them all.
avt_app_library(avt_cli
  SOURCES
    cli/run_command.cpp
    cli/bench_command.cpp
    cli/vector_bench.cpp
    cli/supersample_bench.cpp
    cli/soak_bench.cpp
    cli/scene_command.cpp
    cli/studio_launcher.cpp
  LIBS avt_train avt_studio_sim CLI11::CLI11)

# app/studio has its own list: avt_studio_sim (headless: the simulation thread and session,
# which the soak bench also drives) and avt_studio, the only library that links GLFW and
# ImGui, with its executable avt-studio.
add_subdirectory(studio)

# avt: every headless command; `avt studio` execs avt-studio (cli/studio_launcher.h), so avt
# itself links neither GLFW nor ImGui. The default build makes both; `make demo` builds avt
# alone, without the studio's sources.
add_executable(avt cli/main.cpp)
target_compile_options(avt PRIVATE ${AVT_WARNINGS})
target_link_libraries(avt PRIVATE avt_cli avt_experiment)
