# avt_studio: the Dear ImGui studio (docs/studio.md). The only library that links GLFW and
# ImGui; its UI draws through GL entry points looked up at run time (gl/ui_gl.h), never
# through the gl* symbols libOSMesa exports.
find_package(glfw3 REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

# The headless part: the simulation thread and session, with what they use.
avt_app_library(avt_studio_sim SOURCES
  rate_meter.cpp
  model/orbit_camera.cpp
  sim/session_stats.cpp
  sim/q_history.cpp
  sim/episode_history.cpp
  sim/step_pacer.cpp
  sim/depth_colormap.cpp
  sim/sim_session.cpp
  sim/sim_thread.cpp
  sim/thread_priority.cpp
  sim/thumbnail_worker.cpp
  LIBS avt_study)
target_link_libraries(avt_studio_sim PRIVATE Threads::Threads)

add_library(avt_studio
  world_textures.cpp
  studio_app.cpp
  studio_command.cpp
  gl/ui_gl.cpp
  gl/ui_gl_name.cpp
  gl/ui_texture.cpp
  gl/imgui_renderer.cpp
  gl/frame_readback.cpp
  platform/key_names.cpp
  platform/window_platform.cpp
  platform/offscreen_platform.cpp
  input/keyboard_shortcuts.cpp
  model/scene_edits.cpp
  model/edit_history.cpp
  model/agent_choices.cpp
  model/ui_model.cpp
  model/scene_recovery.cpp
  widgets/widget_registry.cpp
  widgets/named_widgets.cpp
  widgets/flow_layout.cpp
  panels/layout.cpp
  panels/panel_window.cpp
  panels/view_projector.cpp
  panels/target_drag.cpp
  panels/sky_overlay.cpp
  panels/sun_drag.cpp
  panels/edit_fields.cpp
  panels/controls_panel.cpp
  panels/status_bar.cpp
  panels/camera_panel.cpp
  panels/observer_panel.cpp
  panels/plots_panel.cpp
  panels/teleop_panel.cpp
  panels/agent_panel.cpp
  panels/recording_panel.cpp
  panels/help_overlay.cpp
  panels/recovery_banner.cpp
  panels/target_editor.cpp
  panels/scene_params_editor.cpp
  panels/library_browser.cpp
  panels/editor_panel.cpp
  panels/q_over_time_view.cpp
  panels/qmap_view.cpp
  panels/action_stats_view.cpp
  panels/motion_study_view.cpp
  panels/study_panel.cpp
  study/study_worker.cpp
  study/study_results.cpp
  study/qmap_images.cpp
  study/study_dump.cpp
  script/ui_script.cpp
  script/script_player.cpp
  recording/window_recorder.cpp
  recording/status_file.cpp
)
target_include_directories(avt_studio PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_options(avt_studio PRIVATE ${AVT_WARNINGS})
# OSMesa: the offscreen UI context (platform/offscreen_platform.cpp; the engine opens the same
# library for its renderer, engine/render/gl.h); GLFW: the window. Neither libGL nor libOpenGL is linked: a window's GL comes
# from glfwGetProcAddress at run time.
target_link_libraries(avt_studio
  PUBLIC avt_studio_sim PkgConfig::IMGUI
  PRIVATE glfw PkgConfig::OSMESA Threads::Threads)

# `avt studio` runs this executable (app/cli/studio_launcher.h).
add_executable(avt-studio studio_main.cpp)
target_compile_options(avt-studio PRIVATE ${AVT_WARNINGS})
target_link_libraries(avt-studio PRIVATE avt_studio CLI11::CLI11)
