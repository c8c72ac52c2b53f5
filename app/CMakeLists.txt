# The `avt` command line. Its pieces live in a library so tests can drive them.
add_library(avt_cli
  cli/progress_line.cpp
  cli/interrupt.cpp
  cli/video_frame.cpp
  cli/trajectory_log.cpp
  cli/run_command.cpp
  cli/bench_command.cpp
  cli/scene_command.cpp
  eval/episode_runner.cpp
  eval/metrics.cpp
  eval/perturbation_list.cpp
  eval/paper_reference.cpp
  eval/shard.cpp
  eval/evaluation.cpp
  eval/eval_merge.cpp
  eval/eval_command.cpp
  eval/experiment_plan.cpp
  eval/experiment_report.cpp
  eval/experiment_merge.cpp
  eval/experiment_status.cpp
  eval/slurm_plan.cpp
  eval/experiment.cpp
  report/gnuplot.cpp
  report/eval_plots.cpp
  report/eval_report.cpp
)
target_include_directories(avt_cli PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_options(avt_cli PRIVATE ${AVT_WARNINGS})
target_link_libraries(avt_cli PUBLIC avt_agents CLI11::CLI11)
# `avt train` (app/train): DQN training over the environment; no LibTorch include here.
target_sources(avt_cli PRIVATE
  train/reward_variant.cpp
  train/training_scene.cpp
  train/epsilon_greedy_agent.cpp
  train/experience_recorder.cpp
  train/resumable_csv.cpp
  train/training_log.cpp
  train/validation_eval.cpp
  train/training_plots.cpp
  train/trainer.cpp
  train/train_command.cpp
  train/network_bench.cpp
  train/training_jobs.cpp
)
# `avt study qmap|motion` (app/study): what an agent learnt (paper §V-B).
target_sources(avt_cli PRIVATE
  study/held_chaser_agent.cpp
  study/motion_study.cpp
  study/qmap_study.cpp
  study/study_command.cpp
)

add_executable(avt cli/main.cpp)
target_compile_options(avt PRIVATE ${AVT_WARNINGS})
target_link_libraries(avt PRIVATE avt_cli)

# `avt studio` (app/studio has its own list): the only target that links GLFW and ImGui.
add_subdirectory(studio)
target_link_libraries(avt PRIVATE avt_studio)
