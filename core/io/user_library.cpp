#include "core/io/user_library.h"

#include "core/io/device_io.h"
#include "core/io/file_io.h"
#include "core/io/json.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <system_error>

namespace mw {

namespace fs = std::filesystem;

std::string userComponentsDir() {
  const char* xdg = std::getenv("XDG_DATA_HOME");
  if (xdg && xdg[0] == '/') return (fs::path(xdg) / "mountwise" / "components").string();
  const char* home = std::getenv("HOME");
  if (home && home[0]) return (fs::path(home) / ".local" / "share" / "mountwise" / "components").string();
  return {};
}

Result<Component> readComponentFile(const std::string& path) {
  auto text = readFile(path, interchangeReadOptions());
  if (!text) return text.status();
  auto root = json::parse(*text);
  if (!root) return Status::badInput("'" + path + "': " + root.message());
  auto c = parseComponent(*root, "component");
  if (!c) return Status::badInput("'" + path + "': " + c.message());
  return c;
}

UserLibraryListing listUserParts(const std::string& dir) {
  UserLibraryListing out;
  std::error_code ec;
  if (dir.empty() || !fs::is_directory(dir, ec)) return out;
  std::vector<fs::path> files;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".json" && it->is_regular_file(ec)) files.push_back(it->path());
  if (ec) out.problems.push_back("'" + dir + "': " + ec.message());
  std::sort(files.begin(), files.end());
  std::set<std::string> ids;
  for (const auto& f : files) {
    auto c = readComponentFile(f.string());
    if (!c) {
      out.problems.push_back(c.message());
      continue;
    }
    if (!ids.insert(c->id).second) {
      out.problems.push_back("'" + f.string() + "': id '" + c->id +
                             "' is already used by another part; skipped");
      continue;
    }
    out.parts.push_back({f.string(), std::move(c).value()});
  }
  return out;
}

namespace {

std::string fileSafe(const std::string& id) {
  std::string s;
  for (char c : id) s += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_';
  return s.empty() ? std::string("part") : s;
}

} // namespace

std::string userPartPath(const std::string& dir, const std::string& id) {
  const std::string base = fileSafe(id);
  std::error_code ec;
  for (int n = 1;; ++n) {
    const fs::path p = fs::path(dir) / (n == 1 ? base + ".json" : base + "_" + std::to_string(n) + ".json");
    if (!fs::exists(p, ec)) return p.string();
  }
}

Result<std::string> saveUserPart(const std::string& dir, const std::string& componentJson,
                                 const SaveUserPartOptions& opt) {
  if (dir.empty()) return Status::badInput("no user library folder: set XDG_DATA_HOME or HOME");
  auto root = json::parse(componentJson);
  if (!root) return Status::badInput("the part to save is not valid JSON: " + root.message());
  auto c = parseComponent(*root, "component");
  if (!c) return Status::badInput("the part to save is not a valid component: " + c.message());
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return Status::error(ErrorKind::Io, "cannot create '" + dir + "': " + ec.message());
  const std::string path =
      opt.overwrite ? (fs::path(dir) / (fileSafe(c->id) + ".json")).string() : userPartPath(dir, c->id);
  Status w = writeFileAtomic(path, componentJson);
  if (!w) return w;
  return path;
}

std::string addPartCopy(Device& device, const Component& part) {
  Component copy = part;
  const std::string base = part.id.empty() ? std::string("part") : part.id;
  copy.id = base;
  for (int n = 2; device.indexOf(copy.id) >= 0; ++n) copy.id = base + "_" + std::to_string(n);
  device.components.push_back(std::move(copy));
  return device.components.back().id;
}

} // namespace mw
