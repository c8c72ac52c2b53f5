#pragma once
// What a step rebuilds for speed, never what a snapshot would miss: the Bullet world (synced
// from EpisodeState::physics whenever it holds another moment), the camera's framebuffer,
// the draw list, and the StepResult views handed to the caller. One per thread that steps;
// any number per compiled world.
#include <cstdint>
#include <vector>

#include "engine/env/compiled_world.h"
#include "engine/env/observation.h"
#include "engine/physics/physics_world.h"
#include "engine/render/render_target.h"
#include "engine/render/renderer.h"
#include "engine/sensors/camera_model.h"
#include "engine/sensors/depth_model.h"

namespace avt {

struct StepScratch {
  explicit StepScratch(const CompiledWorld& world);  // makes the world's GL context current

  PhysicsWorld physics;            // Bullet, holding the moment `synced_moment`
  RenderTarget camera_target;      // this scratch's camera framebuffer (render_intrinsics' size)
  CameraImages supersampled;       // its read-back before averaging down (camera.supersample > 1)
  std::vector<DrawItem> draw_items;  // reused every frame: no per-frame allocation
  StepResult result;               // views into the state's frame, and its ground truth
  CameraModelScratch camera_model; // the sensor models' float buffers, reused every frame
  DepthModelScratch depth_model;
  std::uint64_t synced_moment = 0; // EpisodeState::moment that `physics` holds (0: none)
};

}  // namespace avt
