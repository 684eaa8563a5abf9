// History: the document a user edits — the detection parameters and the manual edits on top of that detection —
// as a list of states with undo and redo. GL-free; the viewer shows current() and tests step through it.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "arsurf/core/params.h"
#include "arsurf/segment/edits.h"

namespace arsurf::app {

struct DocumentState {
  core::DetectParams params;
  std::vector<segment::Edit> edits;  // applied in order to the detection made with `params`
  bool operator==(const DocumentState&) const = default;
};

class History {
 public:
  explicit History(DocumentState initial = {}, std::size_t limit = 200);

  const DocumentState& current() const { return states_[at_]; }

  // New parameters: a new detection, so the edits (whose surface ids are the old detection's) are dropped — undo
  // brings them back with the old parameters. Equal parameters change nothing.
  void setParams(const core::DetectParams& params, std::string what);
  void addEdit(const segment::Edit& edit);

  bool canUndo() const { return at_ > 0; }
  bool canRedo() const { return at_ + 1 < states_.size(); }
  bool undo();
  bool redo();
  const std::string& undoLabel() const;  // what undo() would take back, "" when nothing
  const std::string& redoLabel() const;

 private:
  void push(DocumentState s, std::string what);
  std::vector<DocumentState> states_;
  std::vector<std::string> labels_;  // labels_[k]: what made states_[k] from states_[k − 1]
  std::size_t at_ = 0, limit_;
};

}  // namespace arsurf::app
