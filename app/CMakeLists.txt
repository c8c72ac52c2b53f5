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
  eval/evaluation.cpp
  eval/eval_command.cpp
  eval/experiment.cpp
  report/gnuplot.cpp
  report/eval_plots.cpp
  report/eval_report.cpp
)
target_include_directories(avt_cli PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_options(avt_cli PRIVATE ${AVT_WARNINGS})
target_link_libraries(avt_cli PUBLIC avt_agents CLI11::CLI11)

add_executable(avt cli/main.cpp)
target_compile_options(avt PRIVATE ${AVT_WARNINGS})
target_link_libraries(avt PRIVATE avt_cli)
