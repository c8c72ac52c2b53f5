#pragma once
// No lost edits: the studio keeps its edited scene in a recovery file while it has unsaved
// edits (every few seconds, and at SIGINT/SIGTERM), and removes the file once there are none.
// A studio that died (SIGKILL, a crash, a power cut) offers the file at its next start.
//
// The file: $AVT_STUDIO_RECOVERY, else $XDG_STATE_HOME/avt/studio-recovery.json, else
// ~/.local/state/avt/studio-recovery.json. One per user: the last studio to edit owns it.
#include <filesystem>
#include <optional>
#include <string>

#include "engine/scene/scene_spec.h"

namespace avt {

struct RecoveredScene {
  SceneSpec scene;       // the edited scene, relative mesh paths against its source file
  std::string saved_at;  // UTC time of the write, ISO 8601
};

class SceneRecovery {
 public:
  static constexpr double kPeriodS = 3.0;  // s, at most this long between an edit and its write

  explicit SceneRecovery(std::filesystem::path file = default_file());
  static std::filesystem::path default_file();
  const std::filesystem::path& file() const { return file_; }

  // The scene a previous studio left, or nullopt when there is none or it cannot be read
  // (then `problem` says why, for the status bar).
  std::optional<RecoveredScene> load(std::string* problem = nullptr) const;

  // Whether kPeriodS has passed since the last update: the caller asks this every UI frame, so
  // that comparing and serialising the draft costs nothing on the frames in between.
  bool due(double now_s) const { return now_s - last_update_s_ >= kPeriodS; }
  // Writes `draft` when it has unsaved edits that changed since the last write; removes the
  // file when there are no unsaved edits. A failed write is retried at the next update.
  void update(const SceneSpec& draft, bool unsaved_edits, double now_s);
  // The same, at once (SIGINT/SIGTERM, quit). Throws std::runtime_error when it cannot write.
  void write_now(const SceneSpec& draft, bool unsaved_edits);

 private:
  std::filesystem::path file_;
  std::string written_;         // the JSON of the last scene written, "" when the file is absent
  double last_update_s_ = -1e9;  // s, UI time of the last update
};

}  // namespace avt
