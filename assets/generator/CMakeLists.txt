# avt_asset_generator: writes the deterministic 18-target library, the chaser model and the
# Earth's texture.
#   stand-alone: cmake -S assets/generator -B /tmp/gen-build && cmake --build /tmp/gen-build
#   regenerate:  /tmp/gen-build/avt_asset_generator assets
# Also usable through add_subdirectory(assets/generator) from the top-level project.
cmake_minimum_required(VERSION 3.20)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(avt_asset_generator LANGUAGES CXX)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

add_executable(avt_asset_generator
  main.cpp
  catalog.cpp
  rng.cpp
  noise.cpp
  model.cpp
  mesh_builder.cpp
  profiles.cpp
  spacecraft_parts.cpp
  mesh_check.cpp
  texture_atlas.cpp
  texture_painters.cpp
  atomic_file.cpp
  obj_writer.cpp
  manifest.cpp
  asteroid.cpp
  capsule.cpp
  rocket.cpp
  satellite.cpp
  station.cpp
  chaser.cpp
  earth_texture.cpp
)
target_compile_features(avt_asset_generator PRIVATE cxx_std_20)
set_target_properties(avt_asset_generator PROPERTIES CXX_EXTENSIONS OFF)
target_link_libraries(avt_asset_generator PRIVATE
  Eigen3::Eigen opencv_core opencv_imgproc opencv_imgcodecs)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  # Reproducible floating point keeps the assets byte-identical: no -ffast-math, and no
  # fused multiply-adds (Clang contracts by default when the target has FMA).
  target_compile_options(avt_asset_generator PRIVATE -Wall -Wextra -Wpedantic -ffp-contract=off)
endif()

# Rewrites the committed assets in the source tree (assets/targets, assets/chaser, assets/earth).
add_custom_target(avt_assets_regenerate
  COMMAND avt_asset_generator ${CMAKE_CURRENT_SOURCE_DIR}/..
  DEPENDS avt_asset_generator
  COMMENT "Regenerating assets/targets, assets/chaser and assets/earth"
  VERBATIM)
