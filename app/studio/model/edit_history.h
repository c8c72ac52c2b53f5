#pragma once
// Undo and redo of scene edits (Ctrl+Z, Ctrl+Shift+Z): every draft the editor made, with a
// label saying what changed, and the position in that list. Edits of the same fields less than
// kMergeFrames UI frames apart merge into one entry (a drag of a number over many frames is
// one edit); an edit after an undo drops the entries after it, as editors do.
#include <string>
#include <vector>

#include "engine/scene/scene_spec.h"

namespace avt {

struct EditEntry {
  SceneSpec scene;        // the draft after this edit
  std::string label;      // "targets[0].motion", "load scenes/x.json", "start"
  std::string merge_key;  // the changed fields; equal keys of consecutive edits merge
  long frame = 0;         // UI frame of the entry's last edit
};

class EditHistory {
 public:
  static constexpr long kMergeFrames = 30;  // UI frames, about a second

  explicit EditHistory(const SceneSpec& initial);

  // Records `scene` as the draft after an edit made in UI frame `frame`; nothing when it
  // equals the current entry. `label` empty: described from the fields that differ
  // (describe_edit); a label of its own never merges ("load FILE").
  void record(const SceneSpec& scene, long frame, const std::string& label = "");
  bool can_undo() const { return current_ > 0; }
  bool can_redo() const { return current_ + 1 < static_cast<int>(entries_.size()); }
  // The draft one edit back / forward (the current one when there is none).
  const SceneSpec& undo();
  const SceneSpec& redo();
  // The draft after entry `index` (clamped).
  const SceneSpec& jump_to(int index);

  const std::vector<EditEntry>& entries() const { return entries_; }
  int current() const { return current_; }

 private:
  std::vector<EditEntry> entries_;
  int current_ = 0;          // index of the entry the draft is at
  bool editing_ = false;     // the last call was an edit (not an undo, redo or jump)
};

// What an edit changed, from the scene files' JSON: the changed fields as a label
// ("targets[0].initial.p_C_T_m", or the first and "+N more") and as a merge key.
struct EditDescription {
  std::string label;
  std::string merge_key;
};
EditDescription describe_edit(const SceneSpec& before, const SceneSpec& after);

}  // namespace avt
