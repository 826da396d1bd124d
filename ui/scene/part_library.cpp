#include "ui/scene/part_library.h"

#include "core/io/file_io.h"
#include "core/io/json.h"
#include "core/io/user_library.h"

#include <glm/common.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <system_error>

namespace mw::ui {
namespace {

namespace fs = std::filesystem;

std::string stem(const std::string& path) { return fs::path(path).stem().string(); }
std::string fileName(const std::string& path) { return fs::path(path).filename().string(); }

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string stringField(const json::Value& v, const char* key) {
  const json::Value* f = v.find(key);
  return f && f->isString() ? f->asString() : std::string();
}

// [x, y, z] of finite numbers.
bool readPoint(const json::Value* v, glm::vec3& out) {
  if (!v || !v->isArray() || v->size() != 3) return false;
  for (size_t k = 0; k < 3; ++k) {
    const json::Value& c = (*v)[k];
    if (!c.isNumber() || !std::isfinite(c.asNumber())) return false;
    out[int(k)] = float(c.asNumber());
  }
  return true;
}

struct Extent {
  glm::vec3 lo{std::numeric_limits<float>::infinity()};
  glm::vec3 hi{-std::numeric_limits<float>::infinity()};
  void add(const glm::vec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  bool empty() const { return lo.x > hi.x; }
  glm::vec3 size() const { return empty() ? glm::vec3(0.0f) : hi - lo; }
};

Result<json::Value> parseObject(const std::string& path, const std::string& text) {
  auto v = json::parse(text);
  if (!v) return Status::badInput(fileName(path) + ": " + v.message());
  if (!v->isObject()) return Status::badInput(fileName(path) + ": not a JSON object");
  return v;
}

// What every part file names: "id" (else the file name without .json) and "name" (else the id).
PartInfo namedPart(PartKind kind, const std::string& path, const json::Value& v) {
  PartInfo p;
  p.kind = kind;
  p.path = path;
  p.id = stringField(v, "id");
  if (p.id.empty()) p.id = stem(path);
  p.name = stringField(v, "name");
  if (p.name.empty()) p.name = p.id;
  return p;
}

} // namespace

int PartLibrary::count(PartKind kind) const {
  return int(std::count_if(parts.begin(), parts.end(), [&](const PartInfo& p) { return p.kind == kind; }));
}

Result<PartInfo> readComponentInfo(const std::string& path, const std::string& text) {
  auto parsed = parseObject(path, text);
  if (!parsed) return parsed.status();
  const json::Value& v = parsed.value();
  PartInfo p = namedPart(PartKind::Component, path, v);
  p.category = lower(stringField(v, "category"));
  if (p.category.empty()) p.category = "other";
  const json::Value* mount = v.find("mount");
  p.mount = mount && mount->isBool() && mount->asBool();

  Extent e;
  if (const json::Value* boxes = v.find("boxes"); boxes && boxes->isArray()) {
    for (const json::Value& b : boxes->items()) {
      glm::vec3 lo, hi;
      if (!b.isObject() || !readPoint(b.find("min"), lo) || !readPoint(b.find("max"), hi)) continue;
      e.add(lo);
      e.add(hi);
      ++p.boxCount;
      if (stringField(b, "role") == "port") ++p.portCount;
    }
  }
  if (p.boxCount == 0)
    return Status::badInput(fileName(path) + ": no valid 'boxes' (each needs 'min' and 'max')");
  p.size = e.size();
  if (const json::Value* f = v.find("fasteners"); f && f->isArray()) p.fastenerCount = int(f->size());
  return p;
}

Result<PartInfo> readEnclosureInfo(const std::string& path, const std::string& text) {
  auto parsed = parseObject(path, text);
  if (!parsed) return parsed.status();
  const json::Value& v = parsed.value();
  const json::Value* hull = v.find("hull");
  if (!hull) {
    if (const json::Value* enc = v.find("enclosure"); enc && enc->isObject()) hull = enc->find("hull");
  }
  PartInfo p = namedPart(PartKind::Enclosure, path, v);
  p.category = "enclosure";
  Extent e;
  int points = 0;
  if (hull && hull->isArray()) {
    for (const json::Value& q : hull->items()) {
      glm::vec3 pt;
      if (!readPoint(&q, pt)) continue;
      e.add(pt);
      ++points;
    }
  }
  if (points < 4) return Status::badInput(fileName(path) + ": 'hull' needs at least 4 points [x, y, z]");
  p.size = e.size();
  return p;
}

PartLibrary loadPartLibrary(const std::string& assetsDir) {
  PartLibrary lib;
  lib.assetsDir = assetsDir;
  auto scan = [&](const char* sub, PartKind kind) {
    std::error_code ec;
    const fs::path dir = fs::path(assetsDir) / sub;
    if (!fs::is_directory(dir, ec)) return;
    std::vector<std::string> files;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      if (it->path().extension() == ".json" && it->is_regular_file(ec)) files.push_back(it->path().string());
    }
    std::sort(files.begin(), files.end()); // directory order is arbitrary: keep the palette stable
    for (const auto& f : files) {
      auto text = readFile(f);
      if (!text) {
        lib.problems.push_back(fileName(f) + ": " + text.message());
        continue;
      }
      auto info = kind == PartKind::Component ? readComponentInfo(f, text.value())
                                              : readEnclosureInfo(f, text.value());
      if (info)
        lib.parts.push_back(std::move(info).value());
      else
        lib.problems.push_back(info.message());
    }
  };
  scan("enclosures", PartKind::Enclosure);
  scan("components", PartKind::Component);
  std::stable_sort(lib.parts.begin(), lib.parts.end(), [](const PartInfo& a, const PartInfo& b) {
    if (a.kind != b.kind) return a.kind == PartKind::Enclosure;
    if (a.category != b.category) return a.category < b.category;
    return a.name < b.name;
  });
  return lib;
}

PartInfo componentInfo(const std::string& path, const Component& c) {
  PartInfo p;
  p.kind = PartKind::Component;
  p.path = path;
  p.id = c.id;
  p.name = c.name.empty() ? c.id : c.name;
  p.category = c.category.empty() ? std::string("other") : lower(c.category);
  p.mount = c.mount;
  Aabb b; // of the boxes, as readComponentInfo measures the shipped parts
  for (const ComponentBox& x : c.boxes) b.extend(x.box);
  p.size = b.empty() ? glm::vec3(0.0f)
                     : glm::vec3(float(b.hi.x() - b.lo.x()), float(b.hi.y() - b.lo.y()),
                                 float(b.hi.z() - b.lo.z()));
  p.boxCount = int(c.boxes.size());
  p.portCount = int(std::count_if(c.boxes.begin(), c.boxes.end(),
                                  [](const ComponentBox& x) { return x.role == BoxRole::Port; }));
  p.fastenerCount = int(c.fasteners.size());
  return p;
}

void addUserParts(PartLibrary& lib, const std::string& userDir) {
  lib.userDir = userDir;
  if (userDir.empty()) return;
  UserLibraryListing listing = listUserParts(userDir);
  std::vector<PartInfo> mine;
  for (const UserPart& u : listing.parts) {
    PartInfo p = componentInfo(u.path, u.component);
    p.user = true;
    mine.push_back(std::move(p));
  }
  std::stable_sort(mine.begin(), mine.end(),
                   [](const PartInfo& a, const PartInfo& b) { return a.name < b.name; });
  lib.parts.insert(lib.parts.end(), mine.begin(), mine.end());
  for (auto& msg : listing.problems) lib.problems.push_back("My parts: " + msg);
}

std::string formatSize(const glm::vec3& s) {
  auto one = [](float v) {
    char buf[32];
    if (v >= 10.0f)
      std::snprintf(buf, sizeof buf, "%.0f", double(v));
    else
      std::snprintf(buf, sizeof buf, "%.1f", double(v));
    return std::string(buf);
  };
  return one(s.x) + " x " + one(s.y) + " x " + one(s.z) + " mm";
}

} // namespace mw::ui
