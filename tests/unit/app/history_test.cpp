// Undo and redo over the viewer's document (parameters + edits), without a window.
#include <gtest/gtest.h>

#include "viewer/history.h"

namespace arsurf::app {
namespace {

using segment::Edit;

Edit del(std::uint32_t id) { return {Edit::Op::Delete, {id}, {}, {}}; }

TEST(History, EditsStepBackAndForth) {
  History h;
  EXPECT_FALSE(h.canUndo());
  h.addEdit(del(3));
  h.addEdit({Edit::Op::Merge, {1, 2}, {}, {}});
  ASSERT_EQ(h.current().edits.size(), 2u);
  EXPECT_EQ(h.undoLabel(), "merge #1 #2");
  ASSERT_TRUE(h.undo());
  EXPECT_EQ(h.current().edits, (std::vector<Edit>{del(3)}));
  EXPECT_EQ(h.redoLabel(), "merge #1 #2");
  ASSERT_TRUE(h.undo());
  EXPECT_TRUE(h.current().edits.empty());
  EXPECT_FALSE(h.undo());
  ASSERT_TRUE(h.redo());
  ASSERT_TRUE(h.redo());
  EXPECT_EQ(h.current().edits.size(), 2u);
  EXPECT_FALSE(h.redo());
}

// New parameters mean a new detection whose surface ids differ: the edits go, and undo brings back both the old
// parameters and the edits made with them.
TEST(History, ParametersDropTheEditsAndUndoRestoresBoth) {
  History h;
  h.addEdit(del(2));
  core::DetectParams p;
  p.growing.mu = 0.5f;
  h.setParams(p, "mu");
  EXPECT_TRUE(h.current().edits.empty());
  EXPECT_FLOAT_EQ(h.current().params.growing.mu, 0.5f);
  ASSERT_TRUE(h.undo());
  EXPECT_FLOAT_EQ(h.current().params.growing.mu, core::GrowingParams{}.mu);
  EXPECT_EQ(h.current().edits, (std::vector<Edit>{del(2)}));
}

TEST(History, EqualParametersChangeNothingAndANewStepDropsRedo) {
  History h;
  h.setParams(core::DetectParams{}, "same");
  EXPECT_FALSE(h.canUndo()) << "setting an equal value is not a step";
  h.addEdit(del(1));
  h.addEdit(del(1));
  ASSERT_TRUE(h.undo());
  h.addEdit(del(4));
  EXPECT_FALSE(h.canRedo());
  EXPECT_EQ(h.current().edits, (std::vector<Edit>{del(1), del(4)}));
}

TEST(History, KeepsAtMostItsLimit) {
  History h({}, 3);
  for (std::uint32_t k = 1; k <= 5; ++k) h.addEdit(del(k));
  int undos = 0;
  while (h.undo()) ++undos;
  EXPECT_EQ(undos, 2);
  EXPECT_EQ(h.current().edits.size(), 3u) << "the oldest steps were forgotten";
}

}  // namespace
}  // namespace arsurf::app
