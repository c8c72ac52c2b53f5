#pragma once
// The step, in the style of MuJoCo's mj_step(model, data): free functions of the compiled
// world (never changed), the episode state (everything that changes) and a scratch (what is
// rebuilt for speed). This is the implementation; Environment only owns one of each.
//
//   StepScratch scratch(*world);
//   EpisodeState state;
//   reset_episode(*world, state, scratch, seed);
//   step(*world, state, scratch, command);   // as often as needed
//
// A copy of `state` (a snapshot) stepped in any scratch of the same world continues bit for
// bit, while no contact was in progress when it was taken (engine/physics/physics_world.h):
// the scratch rebuilds its Bullet world from the state when it holds another moment, and
// observe() gives the snapshot's observation and info without rendering.
//
// The step in phases, for vector environments: step_physics (or reset_physics) on any
// thread; then the camera on the GL context's thread, either draw_camera() or a tile of a
// batch drawn from camera_view(); then finish_frame() on any thread. Together they are
// exactly step() (reset_episode()).
//
// Failure policy: bad indices and arguments from outside throw InputError; draw on the
// thread that owns the world's GL context. Results are views into `state` and `scratch`,
// valid until either changes.
#include <cstdint>
#include <vector>

#include "engine/env/chaser_command.h"
#include "engine/env/compiled_world.h"
#include "engine/env/episode_state.h"
#include "engine/env/observation.h"
#include "engine/env/step_scratch.h"

namespace avt {

// Whole steps.
const StepResult& reset_episode(const CompiledWorld& world, EpisodeState& state, StepScratch& scratch, std::uint64_t seed);
const StepResult& step(const CompiledWorld& world, EpisodeState& state, StepScratch& scratch, const ChaserCommand& command);
// The observation, reward and info of the moment `state` holds, with no render.
const StepResult& observe(const CompiledWorld& world, const EpisodeState& state, StepScratch& scratch);
// Sets target i at p_C_T (m) with attitude q_C_T in the current camera frame, keeping its
// velocities in I. The blur history restarts from the new frame; the step count, lost count
// and generator go on. For studies and the editor.
const StepResult& place_target(const CompiledWorld& world, EpisodeState& state, StepScratch& scratch, std::size_t i,
                               const Eigen::Vector3d& p_C_T_m, const Eigen::Quaterniond& q_C_T);
// The moment of `state` under the sky of `world`, a CompiledWorld::with_sky of the world it
// ran in (the studio's live lighting and sensor edits): the episode's sun, Earth and sensor
// values are drawn again as a reset with the episode's seed draws them (the sensors' noise
// stream restarts), and the camera renders the moment anew as a first frame (the blur history
// restarts; the step count, lost count and physics go on).
const StepResult& change_sky(const CompiledWorld& world, EpisodeState& state, StepScratch& scratch);
// Pushes target i with `force_I_N` (N in I, through its centre of mass) during the next step
// only, as a user's hand would (the studio's Ctrl+drag).
void push_target(const CompiledWorld& world, EpisodeState& state, std::size_t i, const Eigen::Vector3d& force_I_N);

// Phases.
void reset_physics(const CompiledWorld& world, EpisodeState& state, StepScratch& scratch, std::uint64_t seed);
void step_physics(const CompiledWorld& world, EpisodeState& state, StepScratch& scratch, const ChaserCommand& command);
// What the camera sees now (from the scratch's Bullet world): the draw list and its lighting.
// `state` gives the episode's sun and time (scenes with a `lighting` block).
void camera_view(const CompiledWorld& world, const EpisodeState& state, const StepScratch& scratch,
                 std::vector<DrawItem>& items, Lighting& lighting);
// Draws this scratch's camera and reads it back (GL thread).
void draw_camera(const CompiledWorld& world, const EpisodeState& state, StepScratch& scratch);
// The draw alone, into the scratch's camera target (GL thread): draw_camera() is this, then
// scratch.camera_target.read_pixels(). N environments queue their N frames first and read
// them after, so llvmpipe rasterizes one while the next is drawn (the same pixels).
void draw_camera_frame(const CompiledWorld& world, const EpisodeState& state, StepScratch& scratch);
// Converts `tile_px` of `target` into the state's frame, then blur, ground truth and outcome.
// `first_frame` after reset_physics, false after step_physics.
const StepResult& finish_frame(const CompiledWorld& world, EpisodeState& state, StepScratch& scratch,
                               const RenderTarget& target, const PixelRect& tile_px, bool first_frame);
// The same from the scratch's own camera target.
const StepResult& finish_frame(const CompiledWorld& world, EpisodeState& state, StepScratch& scratch, bool first_frame);

// The camera's pose in I for a chaser state (C is axis-aligned with B, at its front face).
Eigen::Isometry3d camera_pose_I(const CompiledWorld& world, const BodyState& chaser);
// The camera's pose at reset: the chaser starts at rest at I's origin, B aligned with I (the
// line of sight the sun's azimuth and elevation are measured from).
Eigen::Isometry3d camera_start_I(const CompiledWorld& world);

}  // namespace avt
