// The studio's frame loop.
//
// [SECTION] index
//   Studio        members in build order: script, scene, simulation, platform, renderer, ...
//   Studio()      start-up: a refused scene or script fails before any window opens
//   frame()       one UI frame: input, newest snapshot, panels, render, intents, outputs
//   outputs       screenshots, window videos, status file
#include "app/studio/studio_app.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "agents/registry.h"
#include "app/common/interrupt.h"
#include "app/studio/frame_limiter.h"
#include "app/studio/gl/frame_readback.h"
#include "app/studio/gl/imgui_renderer.h"
#include "app/studio/imgui_context.h"
#include "app/studio/input/keyboard_shortcuts.h"
#include "app/studio/model/scene_recovery.h"
#include "app/studio/model/ui_model.h"
#include "app/studio/panels/agent_panel.h"
#include "app/studio/panels/camera_panel.h"
#include "app/studio/panels/controls_panel.h"
#include "app/studio/panels/editor_panel.h"
#include "app/studio/panels/help_overlay.h"
#include "app/studio/panels/layout.h"
#include "app/studio/panels/observer_panel.h"
#include "app/studio/panels/plots_panel.h"
#include "app/studio/panels/recovery_banner.h"
#include "app/studio/panels/recording_panel.h"
#include "app/studio/panels/status_bar.h"
#include "app/studio/panels/study_panel.h"
#include "app/studio/panels/teleop_panel.h"
#include "app/studio/platform/offscreen_platform.h"
#include "app/studio/platform/window_platform.h"
#include "app/studio/rate_meter.h"
#include "app/studio/recording/status_file.h"
#include "app/studio/recording/window_recorder.h"
#include "app/studio/script/script_player.h"
#include "app/studio/sim/sim_thread.h"
#include "app/studio/sim/thumbnail_worker.h"
#include "app/studio/study/qmap_images.h"
#include "app/studio/study/study_dump.h"
#include "app/studio/study/study_worker.h"
#include "app/studio/world_textures.h"
#include "engine/io/target_library.h"
#include "engine/scene/scene_json.h"
#include "engine/io/atomic_file.h"

namespace avt {

namespace {

constexpr int kThumbnailPx = 64;  // px, library thumbnails
constexpr int kStudySettleFrames = 2;  // frames: one to draw the outcome, one to record its widgets
constexpr int kQmapCellPx = 12;   // px per grid cell of the Study panel's Q-map textures
using Clock = std::chrono::steady_clock;

std::optional<ScriptPlayer> load_script(const StudioOptions& o) {
  if (o.ui_script.empty()) return std::nullopt;
  return ScriptPlayer(load_ui_script(o.ui_script));
}

// The window size: the script's, else the options'.
cv::Size window_size(const StudioOptions& o, const std::optional<ScriptPlayer>& script) {
  if (script) return {script->script().width_px, script->script().height_px};
  return {o.width_px, o.height_px};
}

// UI frames per second: the script's time step offscreen, the cap in a window.
double frame_rate(const StudioOptions& o, const std::optional<ScriptPlayer>& script) {
  return o.offscreen && script ? script->script().fps : o.max_fps;
}

// The shipped library, or none when assets/targets is missing (user meshes still work).
std::vector<LibraryEntry> library_entries() {
  try {
    return TargetLibrary::shipped().entries();
  } catch (const std::exception&) {
    return {};
  }
}

// What a studio that died left behind, offered once; a file that cannot be read is said.
std::optional<RecoveredScene> offered_recovery(const SceneRecovery& recovery, UiModel& model) {
  std::string problem;
  std::optional<RecoveredScene> recovered = recovery.load(&problem);
  if (!problem.empty()) model.set_message("error: " + problem, true);
  if (recovered) model.set_message("unsaved edits recovered from " + recovery.file().string(), false);
  return recovered;
}

std::unique_ptr<Platform> make_platform(const StudioOptions& o, cv::Size size, double fps, const SceneSpec& scene) {
  if (o.offscreen) return std::make_unique<OffscreenPlatform>(size, 1.0 / fps);
  return std::make_unique<WindowPlatform>(size, "AVT Studio - " + scene.name);
}

}  // namespace

class Studio {
 public:
  explicit Studio(const StudioOptions& options);
  ~Studio();
  int run();

 private:
  bool frame();
  void draw_panels(const PanelContext& ctx);
  void take_snapshot();
  void take_study_outcome();
  void apply_study_effects(const UiEffects& effects);
  void write_outputs(const UiEffects& effects, const std::vector<std::string>& script_screenshots);
  void write_status();

  StudioOptions options_;
  std::optional<ScriptPlayer> script_;
  SceneSpec scene_;
  std::filesystem::path out_;
  cv::Size size_;      // px, requested window size
  double fps_cap_;     // UI frames per second at most
  // The simulation first: a scene the engine refuses stops the studio before a window opens.
  std::unique_ptr<SimThread> sim_;
  ImGuiContextOwner imgui_;
  std::unique_ptr<Platform> platform_;
  ImGuiRenderer renderer_;
  WorldTextures textures_;
  ThumbnailWorker thumbnails_;
  UiModel model_;
  // The edited scene, kept while it has unsaved edits. Off for scripted offscreen runs, which
  // no one is editing, unless AVT_STUDIO_RECOVERY names a file (the tests of it do).
  bool recovering_;
  SceneRecovery recovery_;
  RecoveryBanner recovery_banner_;
  EditorPanel editor_;
  ObserverPanel observer_;
  AgentPanel agent_;
  TeleopPanel teleop_;
  StudyPanel study_panel_;
  StudyWorker study_worker_;
  StudyResults study_;
  WidgetRegistry widgets_;
  SimSnapshot snapshot_;
  std::uint64_t shown_message_id_ = 0;     // last simulation message copied into the model
  std::uint64_t seen_scene_refusals_ = 0;  // scene refusals the model has been told of
  std::vector<UiIntent> intents_;
  bool study_waiting_ = false;   // a study job was started and its outcome has not arrived
  int study_settle_frames_ = 0;  // frames to draw with a new outcome before a script's sync ends
  WindowRecorder window_video_;   // started from the recording panel
  WindowRecorder session_video_;  // offscreen: the whole scripted run, OUT/studio.mp4
  RateMeter ui_rate_;
  FrameLimiter limiter_;
  cv::Mat frame_bgr_;             // the frame read back for screenshots and videos
  long frames_ = 0;
  Clock::time_point t0_ = Clock::now();
};

Studio::Studio(const StudioOptions& o)
    : options_(o),
      script_(load_script(o)),
      scene_(load_scene(o.scene)),
      out_(o.out),
      size_(window_size(o, script_)),
      fps_cap_(frame_rate(o, script_)),
      sim_(std::make_unique<SimThread>(scene_, o.agent, o.seed.value_or(scene_.seed))),
      platform_(make_platform(o, size_, fps_cap_, scene_)),
      renderer_(platform_->gl(), imgui_.background()),
      textures_(platform_->gl()),
      thumbnails_(library_entries(), kThumbnailPx),
      model_(scene_, o.agent, out_),
      recovering_(!o.offscreen || std::getenv("AVT_STUDIO_RECOVERY")),
      recovery_banner_(recovering_ ? offered_recovery(recovery_, model_) : std::nullopt),
      editor_(library_entries()),
      agent_(agent_specs_help()),
      limiter_(fps_cap_) {
  create_output_folder(out_);
  if (o.offscreen) session_video_.start(out_ / "studio.mp4", platform_->framebuffer_size(), fps_cap_);
  install_interrupt_handler();
}

Studio::~Studio() = default;

int Studio::run() {
  while (frame() && !interrupted()) limiter_.wait();
  // SIGINT/SIGTERM or quit: unsaved edits go to the recovery file (unless an offer is still
  // open, whose file stays as the dead studio left it).
  if (recovering_ && !recovery_banner_.pending()) {
    try {
      recovery_.write_now(model_.draft(), model_.unsaved_edits());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "runtime error: cannot keep the unsaved edits: %s\n", e.what());
    }
  }
  // Videos are closed (and renamed into place) even after Ctrl-C.
  window_video_.stop();
  session_video_.stop();
  return interrupted() ? kExitInterrupted : 0;
}

// ---------------------------------------------------------------------------------------------
// One frame
// ---------------------------------------------------------------------------------------------

bool Studio::frame() {
  FrameInput input;
  if (!platform_->begin_frame(input)) return false;
  ImGuiIO& io = ImGui::GetIO();
  // The script's sync waits for the study job too, and for its result to have been laid out
  // (the panel grows with it, so widgets below it move).
  const bool study_busy = study_waiting_ || study_settle_frames_ > 0;
  if (study_settle_frames_ > 0) --study_settle_frames_;
  if (script_)
    script_->inject(io, input, widgets_, ScriptSync{sim_->commands_sent(), snapshot_.commands_applied, study_busy});
  take_snapshot();
  take_study_outcome();

  // Draw: keys and panels turn into intents; nothing changes while drawing.
  ImGui::NewFrame();
  intents_.clear();
  intents_from_keys(input.keys, io.WantTextInput, intents_);
  const double now_s = std::chrono::duration<double>(Clock::now() - t0_).count();
  const PanelContext ctx{model_, snapshot_, textures_.views(), study_, widgets_, intents_, ui_rate_.rate(now_s)};
  draw_panels(ctx);
  widgets_.end_frame();
  ImGui::Render();
  const cv::Size fb = platform_->framebuffer_size();
  renderer_.render(*ImGui::GetDrawData(), fb.width, fb.height);

  // Then the intents apply, and the frame goes to files before it is shown.
  UiEffects effects;
  model_.set_frame(frames_);
  for (const UiIntent& intent : intents_) model_.apply(intent, effects);
  apply_study_effects(effects);
  write_outputs(effects, script_ ? script_->take_screenshots() : std::vector<std::string>{});
  platform_->present();
  for (SimCommand& command : effects.sim) sim_->send(std::move(command));
  ++frames_;
  ui_rate_.tick(now_s);
  if (recovering_ && !recovery_banner_.pending() && recovery_.due(now_s))
    recovery_.update(model_.draft(), model_.unsaved_edits(), now_s);
  write_status();
  const bool script_done = script_ && script_->finished();
  const bool enough_frames = options_.frames > 0 && frames_ >= options_.frames;
  return !effects.quit && !script_done && !enough_frames;
}

void Studio::take_snapshot() {
  // The newest world state, if the simulation published one since the last frame.
  if (sim_->take_latest(snapshot_)) {
    textures_.upload(snapshot_);
    // The model takes over the simulation's own state, its refusals and its messages.
    if (snapshot_.commands_applied == sim_->commands_sent())
      model_.follow_simulation(snapshot_.playing, snapshot_.agent_spec);
    if (snapshot_.scene_refusals != seen_scene_refusals_) {
      seen_scene_refusals_ = snapshot_.scene_refusals;
      model_.scene_refused();
    }
    if (snapshot_.message.id != shown_message_id_) {
      shown_message_id_ = snapshot_.message.id;
      model_.set_message(snapshot_.message.text, snapshot_.message.error);
    }
  }
  for (const auto& [model, rgb] : thumbnails_.take_finished()) textures_.add_thumbnail(model, rgb);
}

void Studio::take_study_outcome() {
  study_.progress = study_worker_.progress();
  std::optional<StudyOutcome> outcome = study_worker_.take_finished();
  if (!outcome) return;
  study_waiting_ = false;
  study_settle_frames_ = kStudySettleFrames;
  std::string message;
  bool error = false;
  const std::uint64_t version = study_.qmap_version;
  study_.take(std::move(*outcome), message, error);
  if (study_.qmap_version != version) textures_.upload_qmap(qmap_images(*study_.qmap, kQmapCellPx));
  model_.set_message(message, error);
  study_.progress = study_worker_.progress();
}

void Studio::apply_study_effects(const UiEffects& e) {
  if (e.cancel_study) study_worker_.cancel();
  if (e.study_job) {
    if (study_worker_.start(*e.study_job)) {
      study_waiting_ = true;  // until its outcome arrives, for the script's sync
      model_.set_message(std::string("computing the ") + study_worker_.progress().what + " in the background", false);
    } else {
      model_.set_message("error: a study is still running (cancel it first)", true);
    }
  }
  if (e.study_dump) {
    // The same writers as `avt study`; a folder that cannot be written is reported, never fatal.
    try {
      const std::vector<std::string> files = dump_study(study_, snapshot_, model_.running(), *e.study_dump);
      model_.set_message("study dumped into " + e.study_dump->string() + " (" + std::to_string(files.size()) +
                             " files)", false);
    } catch (const std::exception& error) {
      model_.set_message(std::string("runtime error: ") + error.what(), true);
    }
  }
}

void Studio::draw_panels(const PanelContext& ctx) {
  const StudioLayout layout = studio_layout(ImGui::GetIO().DisplaySize);
  editor_.draw(ctx, layout.editor);
  // The Study panel takes the centre column; the observer's scene stays in the camera panel.
  if (model_.view().study) {
    study_panel_.draw(ctx, layout.study);
  } else {
    observer_.draw(ctx, layout.observer);
    draw_plots_panel(ctx, layout.plots);
    teleop_.draw(ctx, layout.teleop);
  }
  draw_camera_panel(ctx, layout.camera);
  draw_controls_panel(ctx, layout.controls);
  agent_.draw(ctx, layout.agent);
  draw_recording_panel(ctx, layout.recording);
  draw_status_bar(ctx, layout.status);
  draw_help_overlay(ctx);
  recovery_banner_.draw(ctx);
}

// ---------------------------------------------------------------------------------------------
// Outputs
// ---------------------------------------------------------------------------------------------

void Studio::write_outputs(const UiEffects& e, const std::vector<std::string>& script_screenshots) {
  // Read the frame back only when something wants it (it costs a full-window copy).
  const bool wanted = !e.screenshots.empty() || !script_screenshots.empty() || e.start_window_video ||
                      window_video_.recording() || session_video_.recording();
  if (!wanted) return;
  read_frame_bgr(platform_->gl(), platform_->framebuffer_size(), frame_bgr_);
  // A file that cannot be written is reported, never fatal.
  try {
    for (const std::filesystem::path& path : e.screenshots) {
      write_screenshot(frame_bgr_, path);
      model_.set_message("screenshot " + path.string(), false);
    }
    for (const std::string& name : script_screenshots) write_screenshot(frame_bgr_, out_ / name);
    if (e.start_window_video) {
      window_video_.start(*e.start_window_video, frame_bgr_.size(), fps_cap_);
      model_.set_message("recording the window to " + e.start_window_video->string(), false);
    }
    if (e.stop_window_video)
      model_.set_message("window video closed (" + std::to_string(window_video_.stop()) + " frames)", false);
    window_video_.write(frame_bgr_);
    session_video_.write(frame_bgr_);
  } catch (const std::exception& error) {
    model_.set_message(std::string("runtime error: ") + error.what(), true);
  }
}

void Studio::write_status() {
  if (options_.status_file.empty()) return;
  const cv::Size fb = platform_->framebuffer_size();
  const double now_s = std::chrono::duration<double>(Clock::now() - t0_).count();
  const StudioFrameInfo info{frames_, ui_rate_.rate(now_s), platform_->offscreen(), fb.width, fb.height,
                             sim_->commands_sent(), study_.progress};
  write_status_file(options_.status_file, studio_status(info, model_, snapshot_, widgets_));
}

int run_studio(const StudioOptions& options) {
  Studio studio(options);
  return studio.run();
}

}  // namespace avt
