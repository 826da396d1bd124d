#include "ui/state/project_settings.h"

#include "core/io/file_io.h"

#include <filesystem>

namespace mw::ui {
namespace {

constexpr const char* kFormat = "mountwise-project/1";

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

} // namespace

std::string projectSettingsPathFor(const std::string& projectPath) {
  for (const char* ext : {".design.json", ".device.json", ".mountwise.json", ".json"})
    if (endsWith(projectPath, ext))
      return projectPath.substr(0, projectPath.size() - std::string(ext).size()) + ".mountwise.json";
  return projectPath + ".mountwise.json";
}

json::Value projectSettingsToJson(const ProjectSettings& s) {
  json::Value o = json::Value::object();
  o.set("format", kFormat);
  o.set("strict", s.strict);
  return o;
}

Result<ProjectSettings> parseProjectSettings(const json::Value& root) {
  if (!root.isObject()) return Status::badInput("expected an object");
  const json::Value* fmt = root.find("format");
  if (!fmt || !fmt->isString() || fmt->asString() != kFormat)
    return Status::badInput(std::string("format: expected \"") + kFormat + "\"");
  ProjectSettings s;
  if (const json::Value* v = root.find("strict")) {
    if (!v->isBool()) return Status::badInput("strict: expected true or false");
    s.strict = v->asBool();
  }
  return s;
}

Status writeProjectSettings(const std::string& path, const ProjectSettings& s) {
  return writeFileAtomic(path, json::write(projectSettingsToJson(s)));
}

Result<std::optional<ProjectSettings>> readProjectSettings(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::optional<ProjectSettings>();
  auto text = readFile(path);
  if (!text) return text.status();
  auto root = json::parse(text.value());
  if (!root) return Status::badInput(path + ": " + root.message());
  auto s = parseProjectSettings(root.value());
  if (!s) return Status::badInput(path + ": " + s.message());
  return std::optional<ProjectSettings>(s.value());
}

} // namespace mw::ui
