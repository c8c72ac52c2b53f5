// EditHistory: undo and redo walk the drafts, an edit after an undo drops what was undone,
// edits of one field moments apart merge (a drag), and labels name the changed fields.
#include "app/studio/model/edit_history.h"

#include <gtest/gtest.h>

#include "app/studio/model/scene_edits.h"

namespace avt {
namespace {

SceneSpec scene_with_target() {
  SceneSpec scene;
  add_library_target(scene, "capsule_01");
  return scene;
}

TEST(EditHistory, UndoAndRedoWalkTheDraftsBackAndForth) {
  const SceneSpec start = scene_with_target();
  EditHistory h(start);
  SceneSpec a = start;
  a.targets[0].mass_kg = 1234.5;
  SceneSpec b = a;
  b.seed = 7;
  h.record(a, 10);
  h.record(b, 20);
  ASSERT_EQ(h.entries().size(), 3u);
  EXPECT_TRUE(same_scene(h.undo(), a));
  EXPECT_TRUE(same_scene(h.undo(), start));
  EXPECT_FALSE(h.can_undo());
  EXPECT_TRUE(same_scene(h.undo(), start));  // nothing before the start
  EXPECT_TRUE(same_scene(h.redo(), a));
  EXPECT_TRUE(same_scene(h.redo(), b));
  EXPECT_FALSE(h.can_redo());
}

TEST(EditHistory, AnEditAfterAnUndoDropsTheUndoneEdits) {
  const SceneSpec start = scene_with_target();
  EditHistory h(start);
  SceneSpec a = start;
  a.seed = 1;
  h.record(a, 0);
  h.undo();
  SceneSpec c = start;
  c.targets[0].scale = 2;
  h.record(c, 100);
  ASSERT_EQ(h.entries().size(), 2u);
  EXPECT_EQ(h.entries()[1].label, "targets[0].scale");
  EXPECT_FALSE(h.can_redo());
}

TEST(EditHistory, EditsOfOneFieldMomentsApartAreOneEditAndLaterOnesAreNot) {
  const SceneSpec start = scene_with_target();
  EditHistory h(start);
  SceneSpec s = start;
  // A drag: the depth changes on ten frames in a row.
  for (int frame = 0; frame < 10; ++frame) {
    s.targets[0].initial.p_C_T_m.z() += 0.1;
    h.record(s, frame);
  }
  ASSERT_EQ(h.entries().size(), 2u);
  EXPECT_EQ(h.entries()[1].label, "targets[0].initial.p_C_T_m");
  // The same field a few seconds later is a new edit.
  s.targets[0].initial.p_C_T_m.z() += 1;
  h.record(s, 10 + 3 * EditHistory::kMergeFrames);
  EXPECT_EQ(h.entries().size(), 3u);
  // Undoing the drag goes back to where it started.
  h.undo();
  EXPECT_TRUE(same_scene(h.undo(), start));
}

TEST(EditHistory, LabelsNameEveryChangedFieldAndRecordingTheSameSceneDoesNothing) {
  const SceneSpec start = scene_with_target();
  EditHistory h(start);
  h.record(start, 0);
  EXPECT_EQ(h.entries().size(), 1u);
  SceneSpec s = start;
  s.camera.fov_x_deg = 50;
  s.camera.fov_y_deg = 50;
  h.record(s, 0);
  EXPECT_EQ(h.entries()[1].label, "camera.fov_x_deg +1 more");
  h.record(s, 1, "load x.json");
  EXPECT_EQ(h.entries().size(), 2u);  // unchanged scene: nothing recorded
}

}  // namespace
}  // namespace avt
