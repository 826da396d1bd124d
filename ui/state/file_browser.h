// The in-app file browser behind File > Open, Save As, Export STL and Export BOM (ImGui has no
// native dialog, and a bare path field is no way to find a file): a folder's sub-folders and its
// files of the chosen type, a way up, the recent files, a name field that also takes a typed path,
// and a start folder that follows the project. Pure logic over std::filesystem (the view draws
// it), unit tested in tests/ui.
#pragma once

#include "core/base/result.h"

#include <cstdint>
#include <string>
#include <vector>

namespace mw::ui {

enum class BrowseMode {
  OpenFile,     // pick an existing file
  SaveFile,     // pick or type a file name (the type's extension is added)
  ChooseFolder, // pick a folder, or type the name of a new one inside the current folder
};

struct FileType {
  std::string label;                 // "Mountwise projects (*.design.json, *.device.json)"
  std::vector<std::string> suffixes; // ".design.json", ".device.json"; empty: every file
};

struct FileEntry {
  std::string name;
  bool folder = false;
  uintmax_t bytes = 0;
};

struct FileBrowser {
  BrowseMode mode = BrowseMode::OpenFile;
  std::string folder;             // absolute, normalized
  std::vector<FileEntry> entries; // of `folder`: sub-folders first, then the files of `types[type]`
  std::vector<FileType> types;
  int type = 0;
  std::string name;      // the name field: a file or folder name, or a whole path (absolute, ~/...)
  std::string listError; // the folder could not be read
  bool showHidden = false;

  const FileType* currentType() const {
    return type >= 0 && size_t(type) < types.size() ? &types[size_t(type)] : nullptr;
  }
};

// Lists `folder` (made absolute; "~" is the home folder). On failure (false) the browser stays
// where it was, with listError saying why.
bool browseTo(FileBrowser& b, const std::string& folder);
void browseUp(FileBrowser& b);
void refreshListing(FileBrowser& b); // again, e.g. after changing the type or showHidden
// A click on an entry: a folder is entered, a file's name goes into the name field.
void clickEntry(FileBrowser& b, const FileEntry& e);

// What the name field means: a path as typed (absolute or ~/), else the name inside `folder`.
// SaveFile adds the current type's first suffix when the name has none of its suffixes
// ("robot" -> "robot.design.json"). Empty when the field is empty.
std::string chosenPath(const FileBrowser& b);

// Whether `name` ends with one of the type's suffixes (every name for a type without suffixes).
bool matchesType(const FileType& t, const std::string& name);

// ---- Recent files --------------------------------------------------------------------------------
// Most recent first, at most `limit`, kept in <state dir>/mountwise/recent.txt (XDG_STATE_HOME,
// else ~/.local/state), one absolute path a line. Files that no longer exist are dropped on read.
struct RecentFiles {
  std::vector<std::string> paths;
  size_t limit = 10;
};
std::string recentFilesPath(); // "" without a state directory
RecentFiles loadRecentFiles(const std::string& path = recentFilesPath());
// Puts `file` first and writes the list (atomically); a failure to write is not an error.
void rememberRecent(RecentFiles& recent, const std::string& file,
                    const std::string& path = recentFilesPath());

// Where a browser starts: the folder of `projectPath`, else of the most recent file, else
// `fallback` when it is a folder, else the current directory.
std::string defaultFolder(const std::string& projectPath, const RecentFiles& recent,
                          const std::string& fallback = "");

} // namespace mw::ui
