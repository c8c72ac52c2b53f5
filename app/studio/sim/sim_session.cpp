// The simulation session behind the studio.
//
// [SECTION] index
//   SimSession()       the first world, agent and episode
//   apply(), on(...)   one handler per command; refused input becomes a message
//   rebuild()          a new world from an edited scene (the old one back if refused)
//   step()             agent decides, environment steps, episodes end and restart
//   fill()             the snapshot for the UI
#include "app/studio/sim/sim_session.h"

#include <cstdio>
#include <stdexcept>
#include <opencv2/imgproc.hpp>

#include "agents/agent_fit.h"
#include "engine/image/cv_image.h"
#include "agents/agent_loop.h"
#include "agents/registry.h"
#include "app/studio/sim/depth_colormap.h"
#include "app/study/held_chaser_agent.h"
#include "engine/env/episode_seeds.h"
#include "engine/env/step.h"
#include "engine/env/view_constants.h"
#include "engine/orbit/propellant.h"
#include "engine/orbit/relative_dynamics.h"
#include "engine/io/input_error.h"

namespace avt {

namespace {
constexpr double kCameraVideoFps = 10.0;       // one frame per 0.1 s step: real time, as `avt run`
constexpr std::size_t kSeriesSamples = 1000;   // samples of each plot series handed to the UI
// A command's target index from the UI or a script: out of range is the user's mistake.
void check_target_index(int index, std::size_t count, const char* field) {
  if (index < 0 || static_cast<std::size_t>(index) >= count)
    throw InputError("studio command", field,
                     "target " + std::to_string(index) + " does not exist (the scene has " + std::to_string(count) +
                         " targets)");
}

}  // namespace

SimSession::SimSession(const SceneSpec& scene, const std::string& agent_spec, std::uint64_t seed)
    : env_(std::make_unique<Environment>(scene)),
      observer_(std::make_unique<ObserverCamera>(env_->world())),
      agent_(make_agent(agent_spec)),
      agent_spec_(agent_spec),
      reset_seed_(seed),
      pacer_(scene.episode.control_period_s) {
  start_episode(seed);
}

SimSession::~SimSession() = default;

void SimSession::apply(const SimCommand& command) {
  ++commands_applied_;
  // A refused command leaves the session as it was and says why, in the CLI's words.
  try {
    std::visit([this](const auto& c) { on(c); }, command);
  } catch (const InputError& e) {
    post(true, std::string("error: ") + e.what());
  } catch (const std::exception& e) {
    post(true, std::string("runtime error: ") + e.what());
  }
}

void SimSession::on(const sim::Play& c) {
  playing_ = c.playing;
  pacer_.restart();
}

void SimSession::on(const sim::Step&) {
  // As in MuJoCo's simulate: single steps are for a paused simulation.
  if (!playing_) step();
}

void SimSession::on(const sim::Reset& c) {
  // An edited scene the agent does not fit is refused before the world changes.
  if (c.scene) require_agent_fits(*agent_, *c.scene);
  if (c.scene) rebuild(*c.scene);
  reset_seed_ = c.seed;
  episodes_since_reset_ = 0;
  start_episode(c.seed);
}

void SimSession::on(const sim::ChangeSky& c) {
  // The episode goes on from this moment under the new sky; refused, the old one stays.
  try {
    env_->change_sky(c.scene);
  } catch (const std::invalid_argument& e) {
    ++scene_refusals_;
    throw InputError(c.scene.source_file.string(), "$", std::string("not a live edit: ") + e.what());
  }
  post(false, "sky applied live at step " + std::to_string(env_->last().observation.step));
}

void SimSession::on(const sim::Speed& c) {
  speed_ = c.factor;
  as_fast_as_possible_ = c.as_fast_as_possible;
  pacer_.set_speed(c.factor);
  pacer_.restart();
}

void SimSession::on(const sim::SwitchAgent& c) {
  // The new agent joins the running episode as if it had just started.
  std::unique_ptr<Agent> agent = make_agent(c.spec);
  require_agent_fits(*agent, env_->world()->scene());  // refused: the old agent flies on
  agent->reset(make_agent_context(env_->world()->scene(), env_->world()->intrinsics(), seed_));
  agent_ = std::move(agent);
  agent_spec_ = c.spec;
  // Its statistics join the episode here, in the approach phase.
  session_actions_[agent_spec_].start_episode(env_->last());
}

void SimSession::on(const sim::TeleopKey& c) {
  if (ManualAgent* manual = manual_agent()) c.down ? manual->press(c.key) : manual->release(c.key);
}

void SimSession::on(const sim::TeleopButton& c) {
  if (ManualAgent* manual = manual_agent()) manual->set_held_action(c.action);
}

void SimSession::on(const sim::ReleaseTeleop&) {
  if (ManualAgent* manual = manual_agent()) manual->release_all();
}

void SimSession::on(const sim::Observer& c) { orbit_ = c.orbit; }

void SimSession::on(const sim::CameraVideo& c) {
  if (camera_video_) {
    const int frames = camera_video_->frames_written();
    camera_video_->close();
    camera_video_.reset();
    post(false, "chaser camera video closed (" + std::to_string(frames) + " frames)");
  }
  if (!c.path) return;
  const Intrinsics& k = env_->world()->intrinsics();
  camera_video_ = std::make_unique<VideoWriter>(*c.path, k.width_px, k.height_px, kCameraVideoFps);
  post(false, "recording the chaser camera to " + c.path->string());
}

void SimSession::on(const sim::ExportTrajectory& c) {
  history_.write_csv(c.path);
  post(false, "trajectory written to " + c.path.string() + " (" + std::to_string(history_.rows()) + " rows)");
}

void SimSession::on(const sim::PlaceTarget& c) {
  // The agent carries on from the new frame, as if the target had jumped there.
  const StepInfo& info = env_->last().info;
  check_target_index(c.index, info.targets.size(), "place_target.index");
  // Its attitude in the camera frame now: q_C_T = q_C_I q_I_T.
  const Eigen::Quaterniond q_C_T = Eigen::Quaterniond(camera_pose_I(*env_->world(), info.chaser).rotation()).conjugate() *
                                   info.targets[static_cast<std::size_t>(c.index)].q_I_body;
  const StepResult& result = env_->place_target(static_cast<std::size_t>(c.index), c.p_C_T_m, q_C_T.normalized());
  record(result, -1);
  char text[96];
  std::snprintf(text, sizeof text, "target %d placed at (%.2f, %.2f, %.2f) m in C", c.index, c.p_C_T_m.x(),
                c.p_C_T_m.y(), c.p_C_T_m.z());
  post(false, text);
}

void SimSession::on(const sim::PushTarget& c) {
  check_target_index(c.index, env_->world()->target_count(), "push_target.index");
  push_I_N_.resize(env_->world()->scene().targets.size(), Eigen::Vector3d::Zero());
  push_I_N_[static_cast<std::size_t>(c.index)] = c.force_I_N;
}

void SimSession::rebuild(const SceneSpec& scene) {
  // Only one environment may live at a time on this thread: GL objects are deleted in
  // whichever OSMesa context is current, so the old world goes before the new one is built.
  const SceneSpec previous = env_->world()->scene();
  push_I_N_.clear();  // a new world: no hand on its targets
  observer_.reset();
  env_.reset();
  try {
    env_ = std::make_unique<Environment>(scene);
    observer_ = std::make_unique<ObserverCamera>(env_->world());
  } catch (const InputError&) {
    // The old world comes back, at the start of its episode.
    ++scene_refusals_;
    env_ = std::make_unique<Environment>(previous);
    observer_ = std::make_unique<ObserverCamera>(env_->world());
    start_episode(seed_);
    throw;
  }
  pacer_.set_period(scene.episode.control_period_s);
}

void SimSession::start_episode(std::uint64_t seed) {
  seed_ = seed;
  ended_ = false;
  episode_return_ = 0;
  last_action_ = -1;
  const StepResult& result = begin_episode(*env_, *agent_, seed);
  history_.clear();
  q_history_.clear();
  episode_actions_ = ActionStatistics();
  episode_actions_.start_episode(result);
  session_actions_[agent_spec_].start_episode(result);
  record(result, -1);
}

void SimSession::step() {
  // A finished episode is shown for one step, then the next one starts.
  if (ended_) {
    ++episodes_since_reset_;
    start_episode(stream_seed(reset_seed_, static_cast<std::uint64_t>(episodes_since_reset_)));
    return;
  }
  const ChaserCommand command = decide(*agent_, env_->last());
  const int decision_step = env_->last().observation.step;
  for (std::size_t i = 0; i < push_I_N_.size(); ++i)
    if (!push_I_N_[i].isZero()) env_->push_target(i, push_I_N_[i]);
  const StepResult& result = env_->step(command);
  // The telemetry is still this decision's: only act() changes it.
  q_history_.record(decision_step, discrete_action_of(command), result.info.error_m, agent_->telemetry().q_values);
  last_action_ = command.action;
  episode_return_ += result.reward;
  episode_actions_.record(result, command.action);
  session_actions_[agent_spec_].record(result, command.action);
  record(result, command.action);
  if (result.terminated || result.truncated) {
    ended_ = true;
    stats_.add_episode(result.observation.step, episode_return_);
  }
}

void SimSession::record(const StepResult& result, int action) {
  history_.record(result, action);
  if (!camera_video_) return;
  // Converted into the staging frame's own pixels: allocated once, no header per frame.
  camera_bgr_.create(result.observation.rgb.width_px(), result.observation.rgb.height_px());
  cv::Mat bgr = cv_view(camera_bgr_);
  cv::cvtColor(cv_view(result.observation.rgb), bgr, cv::COLOR_RGB2BGR);
  camera_video_->write(camera_bgr_);
}

void SimSession::pause_with_error(const std::string& text) {
  playing_ = false;
  post(true, text);
}

void SimSession::post(bool error, std::string text) {
  message_.id += 1;
  message_.error = error;
  message_.text = std::move(text);
}

void SimSession::fill_sky(SkyView& sky) const {
  const SceneSpec& scene = env_->world()->scene();
  const EpisodeState& state = env_->state();
  sky.lit = scene.lighting.has_value();
  // Without a block the renderer's fixed sun (engine/env/view_constants.h).
  sky.sun_direction_I = env_->world()->constants().lighting ? state.lighting.sun_direction_I : sun_direction_I();
  sky.earth_visible = sky.lit && state.lighting.earth_visible;
  if (scene.lighting) sky.earth_nadir_I = scene.lighting->earth.nadir_I.normalized();
  sky.orbit_model = scene.orbit.model;
  sky.R_L_I = R_L_I(scene.orbit.boresight);
  sky.T_I_C0 = camera_start_I(*env_->world());
  sky.p_I_target0_m = state.p_I_target0_m;
}

ManualAgent* SimSession::manual_agent() { return dynamic_cast<ManualAgent*>(agent_.get()); }

void SimSession::fill(SimSnapshot& out, double steps_per_s) {
  const StepResult& r = env_->last();
  const Intrinsics& k = env_->world()->intrinsics();
  out.sequence += 1;
  out.commands_applied = commands_applied_;

  // Images: copied, because the environment reuses its buffers on the next step.
  cv_view(r.observation.rgb).copyTo(out.camera_rgb);
  colorize_depth(cv_view(r.observation.depth_m), k.far_m, out.depth_color);
  const Eigen::Vector3d follow_point_I = (r.info.chaser.p_I_m + r.info.targets.at(0).p_I_m) / 2;
  out.T_I_O = orbit_.pose(follow_point_I);
  const CameraImages& view = observer_->render(r.info, env_->state(), out.T_I_O);
  cv_view(view.rgb).copyTo(out.observer_rgb);
  cv_view(view.mask).copyTo(out.observer_mask);
  out.T_I_C = camera_pose_I(*env_->world(), r.info.chaser);
  out.camera = k;
  out.observer = env_->world()->observer_intrinsics();
  out.r_star_m = env_->world()->scene().episode.r_star_m;
  fill_sky(out.sky);

  // Episode state.
  out.info = r.info;
  out.info.mask.release();
  out.step = r.observation.step;
  out.time_s = r.observation.time_s;
  out.reward = r.reward;
  out.episode_return = episode_return_;
  // The spend, as avt run's summary gives it (the delta-v itself is in info).
  const ChaserSpec& chaser = env_->world()->scene().chaser;
  out.propellant_kg = propellant_kg(chaser.mass_kg, r.info.delta_v_mps, chaser.isp_s);
  out.ended = ended_;
  out.action = last_action_;
  out.seed = seed_;
  history_.copy_recent(out.series, kSeriesSamples);

  // Agent and pacing.
  out.agent_spec = agent_spec_;
  out.agent_name = agent_->name();
  out.telemetry = agent_->telemetry();
  out.q_history = q_history_.rows();
  out.episode_actions = episode_actions_;
  out.session_actions = session_actions_;
  out.playing = playing_;
  out.speed = speed_;
  out.as_fast_as_possible = as_fast_as_possible_;
  out.steps_per_s = steps_per_s;

  // Session.
  out.scene_name = env_->world()->scene().name;
  out.target_count = static_cast<int>(env_->world()->scene().targets.size());
  out.episodes = stats_.episodes();
  out.ael = stats_.ael();
  out.aer = stats_.aer();
  out.camera_recording = camera_video_ != nullptr;
  out.camera_video_frames = camera_video_ ? camera_video_->frames_written() : 0;
  out.message = message_;
  out.scene_refusals = scene_refusals_;
}

}  // namespace avt
