#include "app/studio/model/scene_recovery.h"

#include <cstdlib>
#include <ctime>
#include <nlohmann/json.hpp>

#include "engine/io/atomic_file.h"
#include "engine/io/input_error.h"
#include "engine/io/json_reader.h"
#include "engine/scene/scene_json.h"

namespace fs = std::filesystem;

namespace avt {

namespace {

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

nlohmann::json scene_document(const SceneSpec& scene) {
  return {{"source_file", scene.source_file.string()}, {"scene", scene_to_json(scene)}};
}

}  // namespace

SceneRecovery::SceneRecovery(fs::path file) : file_(std::move(file)) {}

fs::path SceneRecovery::default_file() {
  if (const char* explicit_file = std::getenv("AVT_STUDIO_RECOVERY"); explicit_file && *explicit_file)
    return explicit_file;
  if (const char* state = std::getenv("XDG_STATE_HOME"); state && *state)
    return fs::path(state) / "avt" / "studio-recovery.json";
  const char* home = std::getenv("HOME");
  return fs::path(home && *home ? home : "/tmp") / ".local" / "state" / "avt" / "studio-recovery.json";
}

std::optional<RecoveredScene> SceneRecovery::load(std::string* problem) const {
  std::error_code ec;
  if (!fs::is_regular_file(file_, ec)) return std::nullopt;
  try {
    const nlohmann::json document = read_json_file(file_, "studio recovery file");
    RecoveredScene recovered;
    recovered.scene = scene_from_json(document.at("scene"), file_.string());
    recovered.scene.source_file = document.at("source_file").get<std::string>();
    recovered.saved_at = document.value("saved_at", "");
    return recovered;
  } catch (const std::exception& e) {
    if (problem) *problem = std::string("the recovery file cannot be read: ") + e.what();
    return std::nullopt;
  }
}

void SceneRecovery::update(const SceneSpec& draft, bool unsaved_edits, double now_s) {
  last_update_s_ = now_s;
  try {
    write_now(draft, unsaved_edits);
  } catch (const std::exception&) {
    // A full or read-only disk must not stop the studio; the next period tries again.
  }
}

void SceneRecovery::write_now(const SceneSpec& draft, bool unsaved_edits) {
  if (!unsaved_edits) {
    if (!written_.empty() || fs::exists(file_)) {
      std::error_code ignored;
      fs::remove(file_, ignored);
      written_.clear();
    }
    return;
  }
  nlohmann::json document = scene_document(draft);
  const std::string text = document.dump();
  if (text == written_) return;
  document["saved_at"] = utc_now();
  fs::create_directories(file_.parent_path());
  write_file_atomically(file_, document.dump(2) + "\n");
  written_ = text;
}

}  // namespace avt
