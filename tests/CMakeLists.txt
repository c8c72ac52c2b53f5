# Tests mirror the source tree: tests/engine/physics/physics_world_test.cpp tests engine/physics/physics_world.cpp.
# One gtest executable per module (engine, agents, app, studio; the Slurm test is `slow`), each
# TEST registered with ctest, labelled with its module so `ctest -L engine` runs one layer, and
# with a timeout so a hang fails.
find_package(GTest REQUIRED)
include(GoogleTest)

set(AVT_TEST_TIMEOUT_S 900)  # s, per test; the slowest ordinary test takes about 80 s
# Under ASan and UBSan our code runs several times slower (the trainings' replay and batching
# most of all), so a hang is still caught, only later.
if(AVT_SANITIZE OR AVT_FUZZ)
  set(AVT_TEST_TIMEOUT_S 3600)
endif()

# avt_test_module(NAME LABEL SOURCES ... LIBS ... [TIMEOUT s]): one executable for one module's tests.
function(avt_test_module name label)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "TIMEOUT" "SOURCES;LIBS")
  if(NOT arg_TIMEOUT)
    set(arg_TIMEOUT ${AVT_TEST_TIMEOUT_S})
  endif()
  add_executable(${name} ${arg_SOURCES})
  target_compile_options(${name} PRIVATE ${AVT_WARNINGS})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    AVT_SOURCE_DIR="${CMAKE_SOURCE_DIR}" AVT_BINARY_DIR="${CMAKE_BINARY_DIR}")
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${arg_LIBS})
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 120
    PROPERTIES LABELS ${label} TIMEOUT ${arg_TIMEOUT})
endfunction()

# The public engine headers: every header but the GL internals, which only engine/*.cpp and
# the studio's own GL code include, and the OpenCV bridge, which only code that uses OpenCV
# includes. Generated, so a new header is checked without a listing.
set(AVT_ENGINE_INTERNAL_HEADERS engine/render/gl.h engine/render/gl_object.h engine/render/gl_program.h engine/render/gpu_mesh.h
    engine/render/native_context.h engine/render/lit_program.h engine/render/shadow_map.h engine/render/background_cache.h
    engine/env/gpu_scene.h engine/image/cv_image.h)
file(GLOB_RECURSE avt_engine_headers RELATIVE ${CMAKE_SOURCE_DIR} CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/engine/*.h)
list(REMOVE_ITEM avt_engine_headers ${AVT_ENGINE_INTERNAL_HEADERS})
list(SORT avt_engine_headers)
set(avt_public_includes "")
foreach(header ${avt_engine_headers})
  string(APPEND avt_public_includes "#include \"${header}\"\n")
endforeach()
string(REPLACE ";" " " avt_public_list "${avt_engine_headers}")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/public_headers.h
     CONTENT "#pragma once\n${avt_public_includes}#define AVT_PUBLIC_ENGINE_HEADERS \"${avt_public_list}\"\n")

# Engine: tests/engine mirrors engine/.
avt_test_module(engine_tests engine
  SOURCES
    engine/scene/scene_json_test.cpp
    engine/scene/scene_fields_test.cpp
    engine/physics/mass_properties_test.cpp
    engine/physics/physics_world_test.cpp
    engine/physics/attitude_controller_test.cpp
    engine/render/intrinsics_test.cpp
    engine/render/camera_render_test.cpp
    engine/render/depth_conversion_test.cpp
    engine/render/gl_backend_test.cpp
    engine/render/earth_background_test.cpp
    engine/render/cube_faces_test.cpp
    engine/render/legacy_lighting_test.cpp
    engine/render/lit_render_test.cpp
    engine/render/shadow_fit_test.cpp
    engine/env/episode_lighting_test.cpp
    engine/env/observer_camera_test.cpp
    engine/env/live_sky_test.cpp
    engine/env/episode_conditions_test.cpp
    engine/render/supersample_test.cpp
    engine/env/reward_test.cpp
    engine/env/episode_seeds_test.cpp
    engine/orbit/two_body_test.cpp
    engine/orbit/hcw_test.cpp
    engine/orbit/propellant_test.cpp
    engine/orbit/sun_ephemeris_test.cpp
    engine/orbit/earth_shadow_test.cpp
    engine/orbit/orbit_sky_test.cpp
    engine/env/orbit_lighting_test.cpp
    engine/env/orbit_step_test.cpp
    engine/env/pointing_step_test.cpp
    engine/env/pointing_law_test.cpp
    engine/env/perturbation_test.cpp
    engine/env/environment_test.cpp
    engine/env/episode_state_test.cpp
    engine/env/step_test.cpp
    engine/env/vector_env_test.cpp
    engine/env/sensor_readout_test.cpp
    engine/sensors/sensor_state_test.cpp
    engine/sensors/noise_field_test.cpp
    engine/sensors/camera_model_test.cpp
    engine/sensors/depth_model_test.cpp
    engine/io/target_library_test.cpp
    engine/io/mesh_loader_test.cpp
    engine/io/isolated_mesh_import_test.cpp
    engine/io/mesh_wire_test.cpp
    engine/io/texture_path_test.cpp
    engine/io/csv_writer_test.cpp
    engine/io/utc_date_test.cpp
    engine/io/video_writer_test.cpp
    engine/image/image_test.cpp
    engine/image/cv_image_test.cpp
    engine/public_headers_test.cpp
  LIBS avt_engine_cv assimp::assimp opencv_videoio)
target_include_directories(engine_tests PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# EGL and OSMesa are opened on the first GL context, never linked (engine/render/gl.h): no
# engine object may reference a gl*, egl* or OSMesa* symbol, and the headless `avt` binary must
# not need either library.
add_test(NAME Engine.GlIsOpenedNotLinked
  COMMAND ${CMAKE_COMMAND} -E env bash -c
    "! nm -A -u $<TARGET_FILE:avt_engine> | grep -E ' U (gl[A-Z]|egl[A-Z]|OSMesa)' && ! readelf -d $<TARGET_FILE:avt> | grep -E 'NEEDED.*(OSMesa|LLVM|libGL|libEGL)'")
set_tests_properties(Engine.GlIsOpenedNotLinked PROPERTIES LABELS engine TIMEOUT 60)
# A layer above can compile against every public engine header with only Eigen's include path:
# OpenCV (/usr/include/opencv4) and Bullet (/usr/include/bullet) are not on it, so any include
# of theirs fails to compile here.
add_test(NAME Engine.PublicHeadersCompileWithoutOpenCvOrBullet
  COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -I${CMAKE_SOURCE_DIR}
    "-isystem$<JOIN:$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>,;-isystem>"
    -include ${CMAKE_CURRENT_BINARY_DIR}/generated/public_headers.h ${CMAKE_CURRENT_SOURCE_DIR}/engine/empty_main.cpp
  COMMAND_EXPAND_LISTS)
set_tests_properties(Engine.PublicHeadersCompileWithoutOpenCvOrBullet PROPERTIES LABELS engine TIMEOUT 120)

# The committed library is exactly what the deterministic generator writes.
if(TARGET avt_asset_generator)
  add_test(NAME AssetGenerator.ReproducesTheCommittedLibraryByteForByte
    COMMAND ${CMAKE_COMMAND} -E env bash -c
      "out=$(mktemp -d) && $<TARGET_FILE:avt_asset_generator> $out >/dev/null && diff -r $out/targets ${CMAKE_SOURCE_DIR}/assets/targets && diff -r $out/chaser ${CMAKE_SOURCE_DIR}/assets/chaser && rm -rf $out")
  set_tests_properties(AssetGenerator.ReproducesTheCommittedLibraryByteForByte PROPERTIES LABELS engine TIMEOUT 900)
endif()

# Agents: tests/agents mirrors agents/ (the torch-level DQN tests include LibTorch headers).
avt_test_module(agents_tests agents
  SOURCES
    agents/pbvs/frustum_average_test.cpp
    agents/pbvs/initial_box_test.cpp
    agents/pbvs/pid_controller_test.cpp
    agents/pbvs/pbvs_agent_test.cpp
    agents/oracle/oracle_agent_test.cpp
    agents/oracle/discrete_oracle_agent_test.cpp
    agents/manual/manual_agent_test.cpp
    agents/registry_test.cpp
    agents/agent_fit_test.cpp
    agents/dqn/q_network_test.cpp
    agents/dqn/model_requirements_test.cpp
    agents/dqn/replay_buffer_test.cpp
    agents/dqn/td_target_test.cpp
    agents/dqn/state_augmentation_test.cpp
    agents/dqn/auxiliary_head_test.cpp
    agents/dqn/imitation_test.cpp
    agents/dqn/checkpoint_test.cpp
    agents/dqn/frame_encoder_test.cpp
    agents/dqn/shipped_model_test.cpp
    agents/dqn/q_ensemble_test.cpp
    agents/rtd3/rtd3_learner_test.cpp
  LIBS avt_agents avt_torch)
# As avt_torch (agents/CMakeLists.txt): its tests include LibTorch, which clang 14 compiles as C++17 only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  set_target_properties(agents_tests PROPERTIES CXX_STANDARD 17)
endif()

# App: the library pieces, and `avt` end to end as a child process.
avt_test_module(app_tests app
  SOURCES
    app/cli/avt_cli_test.cpp
    app/common/action_statistics_test.cpp
    app/report/gnuplot_test.cpp
    app/eval/metrics_test.cpp
    app/eval/paper_reference_test.cpp
    app/eval/eval_report_test.cpp
    app/eval/eval_command_test.cpp
    app/eval/shard_merge_test.cpp
    app/experiment/experiment_conditions_test.cpp
    app/train/train_command_test.cpp
    app/train/training_pieces_test.cpp
    app/train/training_jobs_test.cpp
    app/study/study_command_test.cpp
  LIBS avt_train nlohmann_json::nlohmann_json opencv_imgcodecs)
add_dependencies(app_tests avt)
add_test(NAME AppLayers.IncludeGraphHasNoCycle COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/app_layers.sh)
add_test(NAME Layers.IncludesPointDownOnly COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/top_layers.sh)
set_tests_properties(Layers.IncludesPointDownOnly PROPERTIES LABELS app TIMEOUT 60)
set_tests_properties(AppLayers.IncludeGraphHasNoCycle PROPERTIES LABELS app TIMEOUT 60)

# A real single-node Slurm (slurm-wlm, munge) started by the test itself.
# The local Slurm test runs the Table 2 quick protocol twice (sharded, then whole): about 7 min
# here, and over 30 min under the sanitizers (it timed out at 1800 s there), so its bound
# grows with theirs.
set(AVT_SLOW_TIMEOUT_S 1800)
if(AVT_SANITIZE OR AVT_FUZZ)
  set(AVT_SLOW_TIMEOUT_S 7200)
endif()
avt_test_module(slow_tests slow
  SOURCES app/experiment/slurm_experiment_test.cpp
    app/experiment/orbit_experiment_test.cpp
    app/experiment/illumination_experiment_test.cpp
  LIBS nlohmann_json::nlohmann_json
  TIMEOUT ${AVT_SLOW_TIMEOUT_S})
add_dependencies(slow_tests avt)

# The studio: tests/app/studio mirrors app/studio.
avt_test_module(studio_tests studio
  SOURCES
    app/studio/model/ui_model_test.cpp
    app/studio/model/edit_history_test.cpp
    app/studio/model/orbit_camera_test.cpp
    app/studio/model/agent_choices_test.cpp
    app/studio/model/live_sky_edit_test.cpp
    app/studio/panels/sky_overlay_test.cpp
    app/studio/panels/sun_drag_test.cpp
    app/studio/sim/sim_session_test.cpp
    app/studio/sim/sim_thread_test.cpp
    app/studio/script/ui_script_test.cpp
    app/studio/studio_offscreen_test.cpp
    app/studio/studio_study_test.cpp
    app/studio/studio_editing_test.cpp
    app/studio/studio_sky_test.cpp
    app/studio/studio_window_test.cpp
  LIBS avt_studio opencv_imgcodecs)
add_dependencies(studio_tests avt)
# The UI draws only through looked-up GL entry points (app/studio/gl/ui_gl.h): no studio object
# may reference a gl* symbol.
add_test(NAME Studio.UiCodeReferencesNoGlSymbolDirectly
  COMMAND ${CMAKE_COMMAND} -E env bash -c
    "! nm -A -u $<TARGET_FILE:avt_studio> | grep -E ' U gl[A-Z]'")
set_tests_properties(Studio.UiCodeReferencesNoGlSymbolDirectly PROPERTIES LABELS studio TIMEOUT 60)

if(TARGET _avt)
  # The Python package (tests/python mirrors python/), with pytest on Debian's interpreter.
  add_test(NAME Python.AvtPackage
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/tests/python)
  # The Gymnasium tests (tests/python/test_gymnasium.py, on the source copy in
  # ../shared/third_party/gymnasium) skip with a reason when it does not import; in CI
  # (CI=true when configured, as `make test` there does) AVT_REQUIRE_GYMNASIUM=1 makes that a failure.
  set(avt_require_gymnasium 0)
  if("$ENV{CI}" STREQUAL "true" OR "$ENV{CI}" STREQUAL "1")
    set(avt_require_gymnasium 1)
  endif()
  set_tests_properties(Python.AvtPackage PROPERTIES LABELS app TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;AVT_REQUIRE_GYMNASIUM=${avt_require_gymnasium}")
endif()

# The documentation (README.md, docs/*.md, agents/*/README.md, assets/models/README.md): every
# repository path it names exists and every results table equals the committed file it cites
# (scripts/check_docs.py); the self-test shows, on temporary copies, that a removed file or a
# changed summary fails the check.
add_test(NAME Docs.PathsAndTablesMatchCommittedResults
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/check_docs.py)
add_test(NAME Docs.CheckFailsOnAMissingFileOrAChangedSummary
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/check_docs.py --self-test)
set_tests_properties(Docs.PathsAndTablesMatchCommittedResults Docs.CheckFailsOnAMissingFileOrAChangedSummary
  PROPERTIES LABELS docs TIMEOUT 120)

# libFuzzer harnesses (clang builds with AVT_FUZZ=ON; scripts/fuzz.sh runs them).
if(AVT_FUZZ)
  add_subdirectory(fuzz)
endif()
