# avt_engine: scene, physics, render, env and io. Knows nothing of agents or app.
add_library(avt_engine
  io/atomic_file.cpp
  io/lazy_module.cpp
  io/image_file.cpp
  io/json_reader.cpp
  io/mesh_loader.cpp
  io/mesh_import_limits.cpp
  io/mesh_wire.cpp
  io/isolated_mesh_import.cpp
  io/texture_path.cpp
  io/target_library.cpp
  io/video_writer.cpp
  io/csv_writer.cpp
  io/utc_date.cpp
  scene/enum_names.cpp
  scene/scene_json.cpp
  scene/scene_fields.cpp
  scene/scene_validation.cpp
  scene/scene_docs.cpp
  physics/attitude_controller.cpp
  physics/mass_properties.cpp
  physics/physics_world.cpp
  render/intrinsics.cpp
  render/gl_backend.cpp
  render/gl_context.cpp
  render/egl_context.cpp
  render/osmesa_context.cpp
  render/gpu_mesh.cpp
  render/render_target.cpp
  render/supersample.cpp
  render/depth_conversion.cpp
  render/gl_program.cpp
  render/star_field.cpp
  render/cube_faces.cpp
  render/earth_background.cpp
  render/background_cache.cpp
  render/renderer.cpp
  render/gl_program.cpp
  render/lit_program.cpp
  render/shadow_map.cpp
  orbit/two_body.cpp
  orbit/lvlh.cpp
  orbit/hcw.cpp
  orbit/propellant.cpp
  sensors/sensor_state.cpp
  sensors/noise_field.cpp
  sensors/row_stripes.cpp
  sensors/camera_model.cpp
  sensors/depth_model.cpp
  orbit/relative_dynamics.cpp
  orbit/sun_ephemeris.cpp
  orbit/earth_shadow.cpp
  orbit/orbit_sky.cpp
  env/action_set.cpp
  env/pointing_law.cpp
  env/reward.cpp
  env/perturbation.cpp
  env/initial_state.cpp
  env/compiled_world.cpp
  env/environment.cpp
  env/step.cpp
  env/step_scratch.cpp
  env/camera_frame.cpp
  env/episode_seeds.cpp
  env/observer_camera.cpp
  env/vector_env.cpp
  env/episode_lighting.cpp
  env/chaser_box.cpp
)
target_include_directories(avt_engine PUBLIC ${CMAKE_SOURCE_DIR})
# The read-back's depth conversion is a select between two IEEE results; without the promise
# that no code reads floating-point exception flags, GCC keeps it a branch and does not
# vectorise it. The values are the same either way (tests/engine/render/depth_conversion_test.cpp).
set_source_files_properties(render/depth_conversion.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
# The camera model's per-value square root: without the promise that no code reads errno,
# GCC keeps a call per value and does not vectorise the noise loop. sqrt's argument is never
# negative there, so the values are the same either way.
set_source_files_properties(sensors/camera_model.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
target_compile_options(avt_engine PRIVATE ${AVT_WARNINGS})
avt_unity_build(avt_engine)
target_compile_definitions(avt_engine PRIVATE AVT_DEFAULT_ASSET_DIR="${CMAKE_SOURCE_DIR}/assets")
target_include_directories(avt_engine SYSTEM PUBLIC ${BULLET_INCLUDE_DIRS})
# OpenCV's core and imgproc only: image files go through stb (engine/io/image_file.h).
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# OpenCV is private: the public headers carry engine images (engine/image/image.h). Code that
# views them in OpenCV (engine/image/cv_image.h) links avt_engine_cv, which adds it.
target_link_libraries(avt_engine
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE opencv_core opencv_imgproc ${BULLET_LIBRARIES} assimp::assimp PkgConfig::STB ${CMAKE_DL_LIBS})
# Neither EGL nor OSMesa is linked: engine/render/gl_context.cpp opens one of them on the first
# GL context (gl.h says why). Their headers are still needed.
target_include_directories(avt_engine PRIVATE ${OSMESA_INCLUDE_DIRS} ${EGL_INCLUDE_DIRS})

# The engine with its OpenCV bridge: for agents, app and tests that use OpenCV on engine images.
add_library(avt_engine_cv INTERFACE)
target_link_libraries(avt_engine_cv INTERFACE avt_engine opencv_core opencv_imgproc)
