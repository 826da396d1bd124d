// The user's own parts: plain component files (the format of assets/components) in
// $XDG_DATA_HOME/mountwise/components/ (default ~/.local/share/mountwise/components/). The palette
// lists them next to the shipped parts; the part editor and `mountwise import-board` save there.
// A device that uses one carries a full copy of the component object (addPartCopy), so the device
// file opens on a machine that has never seen the user's library.
#pragma once

#include "core/base/result.h"
#include "core/model/component.h"
#include "core/model/device.h"

#include <string>
#include <vector>

namespace mw {

// $XDG_DATA_HOME/mountwise/components, or $HOME/.local/share/mountwise/components when
// XDG_DATA_HOME is unset or not absolute (the XDG rule); empty when neither variable helps.
std::string userComponentsDir();

struct UserPart {
  std::string path; // the file it was read from
  Component component;
};

struct UserLibraryListing {
  std::vector<UserPart> parts;       // sorted by file name; ids are unique (first file wins)
  std::vector<std::string> problems; // one message per file that could not be used, naming it
};

// Every *.json file of `dir` that holds a component object. A missing folder is an empty library,
// not an error; a broken file is reported in `problems` and the others are still listed.
UserLibraryListing listUserParts(const std::string& dir);

// One component file ("'x.json': boxes[0].max: must exceed min on every axis").
Result<Component> readComponentFile(const std::string& path);

// A file name for `id` in `dir` that no other part uses: "<id>.json", else "<id>_2.json", ...
// Characters other than letters, digits, '-' and '_' become '_'.
std::string userPartPath(const std::string& dir, const std::string& id);

struct SaveUserPartOptions {
  bool overwrite = false; // false: a new file name if "<id>.json" exists (userPartPath)
};

// Writes `json` (a component object, e.g. componentToJson or boardImportToJson) into `dir`
// atomically (writeFileAtomic), creating the folder; returns the path written. The object must
// parse as a component: a part the library cannot read back is refused before anything is written.
Result<std::string> saveUserPart(const std::string& dir, const std::string& componentJson,
                                 const SaveUserPartOptions& opt = {});

// Adds a full copy of `part` to `device` under an id no other component uses ("<id>", "<id>_2",
// ...); returns that id. Everything else is copied unchanged, so the device no longer needs the
// library: deviceToJson writes the whole component object.
std::string addPartCopy(Device& device, const Component& part);

} // namespace mw
