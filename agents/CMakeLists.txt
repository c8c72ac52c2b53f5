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
avt_unity_build(avt_agents)
# The PBVS trackers use OpenCV's tracking module (KCF, CSRT, legacy MOSSE; it brings the video
# module, home of MIL), which is in ${OpenCV_LIBS}; named here because the agents call it directly.
target_link_libraries(avt_agents PUBLIC avt_engine_cv PRIVATE opencv_tracking opencv_video)

# DRLAVT (agents/dqn): the network spec, replay, file formats and the dqn:PATH agent, with
# no LibTorch. Everything that runs a network is in the LibTorch module below.
add_library(avt_dqn_spec dqn/network_spec.cpp rtd3/actor_spec.cpp)
target_include_directories(avt_dqn_spec PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_options(avt_dqn_spec PRIVATE ${AVT_WARNINGS})
target_link_libraries(avt_dqn_spec PUBLIC avt_engine)

target_sources(avt_agents PRIVATE
  dqn/model_requirements.cpp
  dqn/frame_encoder.cpp
  dqn/frame_history.cpp
  dqn/sum_tree.cpp
  dqn/replay_buffer.cpp
  dqn/checkpoint_file.cpp
  dqn/torch_module.cpp
  dqn/q_model.cpp
  dqn/q_ensemble.cpp
  dqn/dqn_learner.cpp
  dqn/dqn_agent.cpp
  rtd3/rtd3_learner.cpp
  rtd3/rtd3_agent.cpp
)
target_link_libraries(avt_agents PUBLIC avt_dqn_spec)

# libavt_torch.so: the only code that includes LibTorch (agents/dqn/torch_module.h), opened
# on first use so that commands without a network never load LibTorch. Its own library, with
# LibTorch's header precompiled once for its translation units.
add_library(avt_torch SHARED
  dqn/torch_runtime.cpp
  dqn/q_network.cpp
  dqn/convnet.cpp
  dqn/resnet.cpp
  dqn/td_target.cpp
  dqn/state_augmentation.cpp
  dqn/torch_module_impl.cpp
  rtd3/recurrent_actor.cpp
  rtd3/rtd3_torch.cpp
)
target_compile_options(avt_torch PRIVATE ${AVT_WARNINGS})
avt_unity_build(avt_torch)
# clang 14 with libstdc++ 12 cannot compile LibTorch's headers as C++20 (its constexpr
# std::vector needs c10::IValue complete where LibTorch has only declared it): under clang
# (the sanitizer build) the LibTorch code is C++17, which it is written in.
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  set_target_properties(avt_torch PROPERTIES CXX_STANDARD 17)
else()
  target_precompile_headers(avt_torch PRIVATE <torch/torch.h>)
endif()
target_link_libraries(avt_torch PUBLIC avt_dqn_spec ${TORCH_LIBRARIES})
# Where the build puts it: the loader's last resort when it is not beside the executable.
target_compile_definitions(avt_agents PRIVATE AVT_TORCH_MODULE_BUILD_PATH="$<TARGET_FILE:avt_torch>")
add_dependencies(avt_agents avt_torch)
