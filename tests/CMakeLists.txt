# Tests mirror the source tree: tests/engine/physics/world_test.cpp tests engine/physics/world.cpp.
find_package(GTest REQUIRED)
include(GoogleTest)

# avt_test(NAME SOURCE [LIBS...]): one gtest executable, each TEST registered with ctest,
# labelled with its module (the source's top folder: engine, agents or app; studio for
# app/studio) so `ctest -L engine` runs one layer, and with a timeout so a hang fails.
set(AVT_TEST_TIMEOUT_S 900)  # s, per test; the slowest ordinary test takes about 80 s
function(avt_test name source)
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE ${AVT_WARNINGS})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    AVT_SOURCE_DIR="${CMAKE_SOURCE_DIR}" AVT_BINARY_DIR="${CMAKE_BINARY_DIR}")
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${ARGN})
  string(REGEX MATCH "^[a-z]+" module "${source}")
  if(source MATCHES "^app/studio/")
    set(module studio)
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS ${module} TIMEOUT ${AVT_TEST_TIMEOUT_S})
endfunction()

avt_test(scene_json_test engine/scene/scene_json_test.cpp avt_engine)
avt_test(mass_properties_test engine/physics/mass_properties_test.cpp avt_engine)
avt_test(world_test engine/physics/world_test.cpp avt_engine)
avt_test(intrinsics_test engine/render/intrinsics_test.cpp avt_engine)
avt_test(camera_render_test engine/render/camera_render_test.cpp avt_engine)
avt_test(reward_test engine/env/reward_test.cpp avt_engine)
avt_test(perturbation_test engine/env/perturbation_test.cpp avt_engine)
avt_test(environment_test engine/env/environment_test.cpp avt_engine)
avt_test(target_library_test engine/io/target_library_test.cpp avt_engine)

# End-to-end tests of the avt command line (runs build/bin/avt as a child process).
avt_test(avt_cli_test app/cli/avt_cli_test.cpp avt_engine)
add_dependencies(avt_cli_test avt)

# Agents: tests/agents mirrors agents/.
avt_test(frustum_average_test agents/pbvs/frustum_average_test.cpp avt_agents)
avt_test(initial_box_test agents/pbvs/initial_box_test.cpp avt_agents)
avt_test(pid_controller_test agents/pbvs/pid_controller_test.cpp avt_agents)
avt_test(oracle_agent_test agents/oracle/oracle_agent_test.cpp avt_agents)
avt_test(discrete_oracle_agent_test agents/oracle/discrete_oracle_agent_test.cpp avt_agents)
avt_test(pbvs_agent_test agents/pbvs/pbvs_agent_test.cpp avt_agents)

# The committed library is exactly what the deterministic generator writes.
if(TARGET avt_asset_generator)
  add_test(NAME AssetGenerator.ReproducesTheCommittedLibraryByteForByte
    COMMAND ${CMAKE_COMMAND} -E env bash -c
      "out=$(mktemp -d) && $<TARGET_FILE:avt_asset_generator> $out >/dev/null && diff -r $out/targets ${CMAKE_SOURCE_DIR}/assets/targets && diff -r $out/chaser ${CMAKE_SOURCE_DIR}/assets/chaser && rm -rf $out")
  set_tests_properties(AssetGenerator.ReproducesTheCommittedLibraryByteForByte PROPERTIES LABELS engine TIMEOUT 900)
endif()
avt_test(gain_search_test agents/pbvs/gain_search_test.cpp avt_agents)
avt_test(manual_agent_test agents/manual/manual_agent_test.cpp avt_agents)
avt_test(registry_test agents/registry_test.cpp avt_agents)
avt_test(agent_fit_test agents/agent_fit_test.cpp avt_agents)
avt_test(metrics_test app/eval/metrics_test.cpp avt_cli)
avt_test(paper_reference_test app/eval/paper_reference_test.cpp avt_cli)
avt_test(eval_command_test app/eval/eval_command_test.cpp nlohmann_json::nlohmann_json)
add_dependencies(eval_command_test avt)
avt_test(shard_merge_test app/eval/shard_merge_test.cpp nlohmann_json::nlohmann_json)
add_dependencies(shard_merge_test avt)
# A real single-node Slurm (slurm-wlm, munge) started by the test itself.
add_executable(slurm_experiment_test app/eval/slurm_experiment_test.cpp)
target_compile_options(slurm_experiment_test PRIVATE ${AVT_WARNINGS})
target_include_directories(slurm_experiment_test PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(slurm_experiment_test PRIVATE
  AVT_SOURCE_DIR="${CMAKE_SOURCE_DIR}" AVT_BINARY_DIR="${CMAKE_BINARY_DIR}")
target_link_libraries(slurm_experiment_test PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
gtest_discover_tests(slurm_experiment_test WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS slow TIMEOUT 1800)
add_dependencies(slurm_experiment_test avt)
avt_test(mesh_loader_test engine/io/mesh_loader_test.cpp avt_engine assimp::assimp)

# The studio: tests/app/studio mirrors app/studio.
avt_test(studio_ui_model_test app/studio/model/ui_model_test.cpp avt_studio)
avt_test(studio_orbit_camera_test app/studio/model/orbit_camera_test.cpp avt_studio)
avt_test(studio_agent_choices_test app/studio/model/agent_choices_test.cpp avt_studio)
avt_test(studio_sim_session_test app/studio/sim/sim_session_test.cpp avt_studio)
avt_test(studio_sim_thread_test app/studio/sim/sim_thread_test.cpp avt_studio)
avt_test(studio_ui_script_test app/studio/script/ui_script_test.cpp avt_studio)
avt_test(studio_offscreen_test app/studio/studio_offscreen_test.cpp avt_studio)
add_dependencies(studio_offscreen_test avt)
avt_test(studio_window_test app/studio/studio_window_test.cpp avt_studio)
add_dependencies(studio_window_test avt)
# The UI draws only through looked-up GL entry points (app/studio/gl/ui_gl.h): no studio object
# may reference a gl* symbol, except the thumbnail worker, which drives the engine's renderer on
# its own OSMesa thread.
add_test(NAME Studio.UiCodeReferencesNoGlSymbolDirectly
  COMMAND ${CMAKE_COMMAND} -E env bash -c
    "! nm -A -u $<TARGET_FILE:avt_studio> | grep -v 'thumbnail_worker\\.cpp\\.o' | grep -E ' U gl[A-Z]'")
set_tests_properties(Studio.UiCodeReferencesNoGlSymbolDirectly PROPERTIES LABELS studio TIMEOUT 60)

# DRLAVT: tests/agents/dqn mirrors agents/dqn (the torch-level tests include LibTorch headers).
avt_test(q_network_test agents/dqn/q_network_test.cpp avt_agents ${TORCH_LIBRARIES})
avt_test(model_requirements_test agents/dqn/model_requirements_test.cpp avt_agents)
avt_test(replay_buffer_test agents/dqn/replay_buffer_test.cpp avt_agents)
avt_test(td_target_test agents/dqn/td_target_test.cpp avt_agents ${TORCH_LIBRARIES})
avt_test(checkpoint_test agents/dqn/checkpoint_test.cpp avt_agents ${TORCH_LIBRARIES})
avt_test(frame_encoder_test agents/dqn/frame_encoder_test.cpp avt_agents)
# `avt train` and `avt study` end to end (run build/bin/avt as a child process).
avt_test(train_command_test app/train/train_command_test.cpp avt_agents nlohmann_json::nlohmann_json)
add_dependencies(train_command_test avt)
avt_test(study_command_test app/study/study_command_test.cpp avt_agents nlohmann_json::nlohmann_json)
add_dependencies(study_command_test avt)
