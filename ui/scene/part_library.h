// The parts palette's contents: the enclosures in assets/enclosures/*.json, the components in
// assets/components/*.json and the user's own parts ("My parts", core/io/user_library.h). Reads only what the
// palette shows (name, category, size, counts) and tolerates files that are missing fields or half written:
// such a file becomes a problem line, never a failure of the whole library. Pure logic.
#pragma once

#include "core/base/result.h"
#include "core/model/component.h"

#include <glm/vec3.hpp>

#include <string>
#include <vector>

namespace mw::ui {

enum class PartKind { Enclosure, Component };

struct PartInfo {
  PartKind kind = PartKind::Component;
  std::string path;     // the JSON file
  std::string id;       // "id", else the file name without .json
  std::string name;     // "name", else the id
  std::string category; // "category" in lower case, else "other" ("enclosure" for enclosures)
  glm::vec3 size{0.0f}; // bounding size in mm: of the boxes, or of the hull points
  int boxCount = 0;
  int portCount = 0;
  int fastenerCount = 0;
  bool mount = false;
  bool user = false; // from the user library ("My parts"), not shipped
};

struct PartLibrary {
  std::vector<PartInfo> parts;       // enclosures first, then by category, then by name
  std::vector<std::string> problems; // "battery.json: no valid 'boxes'"
  std::string assetsDir;
  std::string userDir; // the user library (userComponentsDir()); empty: none

  int count(PartKind kind) const;
};

// Reads <assetsDir>/enclosures/*.json and <assetsDir>/components/*.json. Missing folders are
// simply empty (the library is being written while the app runs).
PartLibrary loadPartLibrary(const std::string& assetsDir);

// Appends the components of the user library `userDir` (listUserParts: fully read, so each can be
// dropped) as user parts, sorted by name; its unreadable files become problem lines.
void addUserParts(PartLibrary& library, const std::string& userDir);
// The palette entry of a component read from `path`.
PartInfo componentInfo(const std::string& path, const Component& c);

// One file's text; `path` names it in messages and gives the fallback id.
Result<PartInfo> readComponentInfo(const std::string& path, const std::string& text);
// Accepts {"hull": [...]} or a device-style {"enclosure": {"hull": [...]}}.
Result<PartInfo> readEnclosureInfo(const std::string& path, const std::string& text);

// "62 x 53 x 15 mm" (whole millimetres above 10 mm, one decimal below).
std::string formatSize(const glm::vec3& size);

} // namespace mw::ui
