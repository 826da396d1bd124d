// Snapshot undo: before an edit the caller records the document as it is; undo swaps it back.
// Devices are small (tens of parts), so whole snapshots are cheaper to get right than inverse
// commands, and any edit (including one from the optimizer) is undoable the same way.
#pragma once

#include "core/base/assert.h"

#include <cstddef>
#include <deque>
#include <string>
#include <utility>

namespace mw::ui {

template <typename T>
class UndoHistory {
public:
  explicit UndoHistory(size_t limit = 200) : limit_(limit) {
    MW_ASSERT(limit > 0, "UndoHistory limit must be > 0");
  }

  // Call before changing `current`: keeps its state under `label` ("Move battery") and drops the
  // redo list. A drag records once at its start, not on every frame.
  void record(std::string label, const T& current) {
    undo_.push_back(Entry{std::move(label), current});
    if (undo_.size() > limit_) undo_.pop_front();
    redo_.clear();
  }

  bool canUndo() const { return !undo_.empty(); }
  bool canRedo() const { return !redo_.empty(); }
  const std::string& undoLabel() const { return canUndo() ? undo_.back().label : empty_; }
  const std::string& redoLabel() const { return canRedo() ? redo_.back().label : empty_; }
  size_t undoCount() const { return undo_.size(); }
  size_t redoCount() const { return redo_.size(); }

  // Restores the last recorded state into `current` (which moves to the redo list).
  bool undo(T& current) { return step(undo_, redo_, current); }
  bool redo(T& current) { return step(redo_, undo_, current); }

  void clear() {
    undo_.clear();
    redo_.clear();
  }

private:
  struct Entry {
    std::string label;
    T state;
  };
  static bool step(std::deque<Entry>& from, std::deque<Entry>& to, T& current) {
    if (from.empty()) return false;
    Entry e = std::move(from.back());
    from.pop_back();
    std::swap(current, e.state); // e now holds the state we leave, under the same label
    to.push_back(std::move(e));
    return true;
  }

  size_t limit_;
  std::deque<Entry> undo_, redo_;
  std::string empty_;
};

} // namespace mw::ui
