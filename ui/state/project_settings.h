// Mountwise's own project file, "<name>.mountwise.json", beside the interchange pair
// ("<name>.device.json", "<name>.design.json"). It holds the settings that are the app's and not
// the shared design format's (other tools read that pair, so it stays exactly the spec):
//   {"format": "mountwise-project/1", "strict": true}
// strict: the maker-ready setting (core/analysis/maker_ready.h) the inspector and Automatic use.
// A project without the file (saved by an older version, or a device from elsewhere) opens with
// the defaults below.
#pragma once

#include "core/base/result.h"
#include "core/io/json.h"

#include <optional>
#include <string>

namespace mw::ui {

struct ProjectSettings {
  bool strict = true; // maker-ready: on for new projects (issue 15)
};

// "robot.design.json", "robot.device.json" and "robot.json" -> "robot.mountwise.json".
std::string projectSettingsPathFor(const std::string& projectPath);

json::Value projectSettingsToJson(const ProjectSettings& s);
// The message names the field ("strict: expected true or false").
Result<ProjectSettings> parseProjectSettings(const json::Value& root);

// Written atomically (writeFileAtomic).
Status writeProjectSettings(const std::string& path, const ProjectSettings& s);
// nullopt when there is no file; an error naming the file and the field when it does not parse.
Result<std::optional<ProjectSettings>> readProjectSettings(const std::string& path);

} // namespace mw::ui
