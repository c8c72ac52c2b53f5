#include "app/studio/model/edit_history.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>

#include "app/studio/model/scene_edits.h"
#include "engine/scene/scene_json.h"

namespace avt {

namespace {

// "/targets/0/initial/p_C_T_m/1" -> "targets[0].initial.p_C_T_m": array elements of a
// vector (a trailing index) belong to their field; other indices name their element.
std::string field_of(const std::string& pointer) {
  std::vector<std::string> parts;
  for (std::size_t start = 1; start <= pointer.size();) {
    const std::size_t end = std::min(pointer.find('/', start), pointer.size());
    parts.push_back(pointer.substr(start, end - start));
    start = end + 1;
  }
  const auto is_index = [](const std::string& p) { return !p.empty() && std::all_of(p.begin(), p.end(), ::isdigit); };
  if (parts.size() > 1 && is_index(parts.back())) parts.pop_back();
  std::string field;
  for (const std::string& p : parts) {
    if (is_index(p))
      field += "[" + p + "]";
    else
      field += (field.empty() ? "" : ".") + p;
  }
  return field;
}

}  // namespace

EditDescription describe_edit(const SceneSpec& before, const SceneSpec& after) {
  // JSON Patch (RFC 6902) between the two scene files names every changed field.
  const nlohmann::json patch = nlohmann::json::diff(scene_to_json(before), scene_to_json(after));
  std::set<std::string> fields;
  for (const nlohmann::json& op : patch) fields.insert(field_of(op["path"].get<std::string>()));
  EditDescription d;
  for (const std::string& f : fields) d.merge_key += f + ";";
  if (fields.empty()) return d;
  d.label = *fields.begin();
  if (fields.size() > 1) d.label += " +" + std::to_string(fields.size() - 1) + " more";
  return d;
}

EditHistory::EditHistory(const SceneSpec& initial) { entries_.push_back({initial, "start", ""}); }

void EditHistory::record(const SceneSpec& scene, long frame, const std::string& label) {
  EditEntry& here = entries_[static_cast<std::size_t>(current_)];
  if (same_scene(scene, here.scene)) return;
  EditDescription d = describe_edit(here.scene, scene);
  if (!label.empty()) d = {label, ""};
  // The same fields as the edit just before, moments ago: one edit still going (a drag).
  const bool merges = editing_ && current_ > 0 && !d.merge_key.empty() && d.merge_key == here.merge_key &&
                      frame - here.frame < kMergeFrames;
  editing_ = true;
  if (merges) {
    here.scene = scene;
    here.frame = frame;
    return;
  }
  // An edit after undos replaces the entries that were undone.
  entries_.resize(static_cast<std::size_t>(current_) + 1);
  entries_.push_back({scene, d.label, d.merge_key, frame});
  current_ = static_cast<int>(entries_.size()) - 1;
}

const SceneSpec& EditHistory::undo() {
  editing_ = false;
  if (can_undo()) --current_;
  return entries_[static_cast<std::size_t>(current_)].scene;
}

const SceneSpec& EditHistory::redo() {
  editing_ = false;
  if (can_redo()) ++current_;
  return entries_[static_cast<std::size_t>(current_)].scene;
}

const SceneSpec& EditHistory::jump_to(int index) {
  editing_ = false;
  current_ = std::clamp(index, 0, static_cast<int>(entries_.size()) - 1);
  return entries_[static_cast<std::size_t>(current_)].scene;
}

}  // namespace avt
