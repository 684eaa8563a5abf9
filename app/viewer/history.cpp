// Undo/redo over whole document states: small values, so a step is a copy and nothing can get out of sync.
#include "history.h"

namespace arsurf::app {

namespace {
const std::string kNothing;
}

History::History(DocumentState initial, std::size_t limit) : states_{std::move(initial)}, labels_{""}, limit_(limit) {}

void History::push(DocumentState s, std::string what) {
  if (s == current()) return;
  states_.resize(at_ + 1);  // a new step drops the redo branch
  labels_.resize(at_ + 1);
  states_.push_back(std::move(s));
  labels_.push_back(std::move(what));
  if (states_.size() > limit_) {  // forget the oldest
    states_.erase(states_.begin());
    labels_.erase(labels_.begin());
  }
  at_ = states_.size() - 1;
}

void History::setParams(const core::DetectParams& params, std::string what) {
  if (params == current().params) return;
  push({params, {}}, std::move(what));
}

void History::addEdit(const segment::Edit& edit) {
  DocumentState s = current();
  s.edits.push_back(edit);
  push(std::move(s), segment::describe(edit));
}

bool History::undo() {
  if (!canUndo()) return false;
  --at_;
  return true;
}

bool History::redo() {
  if (!canRedo()) return false;
  ++at_;
  return true;
}

const std::string& History::undoLabel() const { return canUndo() ? labels_[at_] : kNothing; }
const std::string& History::redoLabel() const { return canRedo() ? labels_[at_ + 1] : kNothing; }

}  // namespace arsurf::app
