// Autosave and crash recovery. Pure logic (no GL), unit tested in tests/ui.
//
// A project that was saved before ("NAME.design.json") is autosaved while it has unsaved changes,
// at most every 30 s, to one sidecar file next to it, "NAME.design.json.autosave.json", never over
// the project itself. The sidecar holds the device and the design together ({"format":
// "mountwise-autosave/1", "project": ..., "device": {...}, "design": {...}}), so one atomic write
// (writeFileAtomic: temporary file, fsync, rename) can never leave a device and a design that do
// not belong together. The write runs on a worker (BackgroundTask) with a copy of the document.
// Saving the project removes the sidecar, and so does discarding the changes. A project that was
// never saved is autosaved too, to "$XDG_STATE_HOME/mountwise/untitled.autosave.json" (default
// ~/.local/state), and offered when the app next starts without a project.
//
// On the next start (or when the project is opened again) an autosave that is newer than the
// project files is offered for recovery: Recover loads it (marked unsaved), Discard deletes it.
#pragma once

#include "core/base/result.h"
#include "ui/state/document.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace mw::ui {

struct AppState;

inline constexpr double kAutosaveIntervalSeconds = 30.0;

// "x.design.json" -> "x.design.json.autosave.json"; "" (never saved) -> untitledAutosavePath().
std::string autosavePathFor(const std::string& projectPath);
// The one sidecar of unsaved work, in the user's state directory ("" when there is no HOME).
std::string untitledAutosavePath();

// The sidecar's bytes for a document (realized like saveDocument); `projectPath` is recorded in it.
Result<std::string> autosaveText(const Document& doc, const std::string& projectPath);
// Writes it atomically.
Status writeAutosave(const Document& doc, const std::string& projectPath, const std::string& autosavePath);
// A document from a sidecar: its path is the recorded project path, and it is dirty.
Result<Document> readAutosave(const std::string& autosavePath);
// Removes the sidecar of a project (no error when there is none).
void removeAutosave(const std::string& projectPath);
// Same, after waiting for an autosave still being written (it would bring the file back).
void dropAutosave(AppState& state, const std::string& projectPath);

// ---- When to write -----------------------------------------------------------------------------

// Decides when an autosave is due: only where there is a sidecar to write (hasTarget), only with
// unsaved changes made since the last autosave, and at most once per interval.
struct AutosaveClock {
  double interval = kAutosaveIntervalSeconds;
  double lastWrite = 0.0;       // seconds (any monotonic clock); the start counts as a write
  uint64_t writtenRevision = 0; // the document revision in the last autosave
  bool due(double now, bool hasTarget, bool dirty, uint64_t revision) const;
  void wrote(double now, uint64_t revision) {
    lastWrite = now;
    writtenRevision = revision;
  }
};

// ---- Recovery ----------------------------------------------------------------------------------

// The decision itself: offer when an autosave exists and the project does not, or the autosave
// was written after the project (its newest file: design or device).
bool shouldOfferRecovery(std::optional<std::filesystem::file_time_type> project,
                         std::optional<std::filesystem::file_time_type> autosave);

struct RecoveryOffer {
  bool offer = false;
  std::string projectPath;
  std::string autosavePath;
  std::string reason; // why not, or "autosave from 14:02:31 is newer than the project (13:50:02)"
};

// Looks at the files of a project (design path) and its sidecar. An autosave that does not parse
// is not offered (and reason says why).
RecoveryOffer checkRecovery(const std::string& projectPath);

// Once a frame on the UI thread: collects a finished write and starts the next one when due.
// `now` in seconds of a monotonic clock.
void tickAutosave(AppState& state, double now);
// The recovery dialog's answer: Recover puts the autosave into the workspace (unsaved); Discard
// deletes it.
void answerRecovery(AppState& state, bool recover);
// After a project was opened: offers its autosave if there is a newer one; with no project (the
// example or an empty workspace), the untitled autosave if there is one. No offer when `allowed`
// is false: scripted runs never stop on a dialog.
void offerRecovery(AppState& state, bool allowed = true);

} // namespace mw::ui
