# avt_agents: the Agent interface and the agents. Depends on avt_engine only.
add_library(avt_agents
  agent.cpp
  agent_loop.cpp
  agent_fit.cpp
  registry.cpp
  idle/idle_agent.cpp
  random/random_agent.cpp
  manual/script_agent.cpp
  manual/manual_agent.cpp
  pbvs/initial_box.cpp
  pbvs/frustum_average.cpp
  pbvs/pid_controller.cpp
  pbvs/pbvs_gains.cpp
  pbvs/position_servo.cpp
  pbvs/visual_tracker.cpp
  pbvs/pbvs_agent.cpp
  oracle/oracle_agent.cpp
  oracle/discrete_oracle_agent.cpp
)
target_include_directories(avt_agents PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_options(avt_agents PRIVATE ${AVT_WARNINGS})
# The PBVS trackers use OpenCV's tracking module (KCF, CSRT, legacy MOSSE; it brings the video
# module, home of MIL), which is in ${OpenCV_LIBS}; named here because the agents call it directly.
target_link_libraries(avt_agents PUBLIC avt_engine PRIVATE ${OpenCV_LIBS})

# DRLAVT (agents/dqn): Q-networks, replay, learner and the dqn:PATH agent. Only these sources
# include LibTorch, so only they pay its compile cost.
target_sources(avt_agents PRIVATE
  dqn/network_spec.cpp
  dqn/model_requirements.cpp
  dqn/frame_encoder.cpp
  dqn/frame_history.cpp
  dqn/sum_tree.cpp
  dqn/replay_buffer.cpp
  dqn/torch_runtime.cpp
  dqn/q_network.cpp
  dqn/convnet.cpp
  dqn/resnet.cpp
  dqn/checkpoint_file.cpp
  dqn/q_model.cpp
  dqn/td_target.cpp
  dqn/dqn_learner.cpp
  dqn/dqn_agent.cpp
)
target_link_libraries(avt_agents PRIVATE ${TORCH_LIBRARIES})
