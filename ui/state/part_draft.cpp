#include "ui/state/part_draft.h"

#include "core/base/assert.h"
#include "core/io/device_io.h"
#include "core/io/file_io.h"

#include <algorithm>
#include <cmath>
#include <regex>

namespace mw::ui {
namespace {

const std::optional<AccessDraft> kNoAccess;
const std::string kNoName;

void syncExtras(PartDraft& d) { d.extras.resize(d.part.boxes.size()); }

// An access object as the loader reads it: dir one of the six axes, clearance and reach >= 0.
// Anything else is left out (the loader that validates access owns the messages for it).
std::optional<AccessDraft> readAccess(const json::Value& v) {
  if (!v.isObject()) return std::nullopt;
  const json::Value* dir = v.find("dir");
  if (!dir || !dir->isArray() || dir->size() != 3) return std::nullopt;
  Vec3 d;
  for (size_t k = 0; k < 3; ++k) {
    if (!(*dir)[k].isNumber()) return std::nullopt;
    d[Eigen::Index(k)] = (*dir)[k].asNumber();
  }
  if (!d.allFinite() || std::abs(d.norm() - 1.0) > 1e-9 ||
      (axisDirection(axisDirectionIndex(d)) - d).norm() > 1e-9)
    return std::nullopt;
  AccessDraft a;
  a.dir = axisDirection(axisDirectionIndex(d));
  if (const json::Value* c = v.find("clearance")) {
    if (!c->isNumber() || !std::isfinite(c->asNumber()) || c->asNumber() < 0) return std::nullopt;
    a.clearance = c->asNumber();
  }
  if (const json::Value* r = v.find("reach")) {
    if (!r->isNumber() || !std::isfinite(r->asNumber()) || r->asNumber() < 0) return std::nullopt;
    a.reach = r->asNumber();
  }
  return a;
}

} // namespace

const std::string& boxName(const PartDraft& d, size_t box) {
  return box < d.extras.size() ? d.extras[box].name : kNoName;
}

void setBoxName(PartDraft& d, size_t box, std::string name) {
  MW_ASSERT(box < d.part.boxes.size(), "setBoxName: no such box");
  syncExtras(d);
  d.extras[box].name = std::move(name);
}

const std::optional<AccessDraft>& boxAccess(const PartDraft& d, size_t box) {
  return box < d.extras.size() ? d.extras[box].access : kNoAccess;
}

void setBoxAccess(PartDraft& d, size_t box, std::optional<AccessDraft> access) {
  MW_ASSERT(box < d.part.boxes.size(), "setBoxAccess: no such box");
  syncExtras(d);
  d.extras[box].access = std::move(access);
}

void addBox(PartDraft& d, const ComponentBox& box) {
  syncExtras(d);
  d.part.boxes.push_back(box);
  d.extras.emplace_back();
}

void removeBox(PartDraft& d, size_t box) {
  MW_ASSERT(box < d.part.boxes.size(), "removeBox: no such box");
  syncExtras(d);
  d.part.boxes.erase(d.part.boxes.begin() + std::ptrdiff_t(box));
  d.extras.erase(d.extras.begin() + std::ptrdiff_t(box));
}

Vec3 axisDirection(int index) {
  MW_ASSERT(index >= 0 && index < 6, "axisDirection: index 0..5");
  return Vec3::Unit(index / 2) * (index % 2 == 0 ? 1.0 : -1.0);
}

int axisDirectionIndex(const Vec3& dir) {
  int best = 0;
  double bestDot = -1e300;
  for (int i = 0; i < 6; ++i) {
    const double dot = axisDirection(i).dot(dir);
    if (dot > bestDot) {
      bestDot = dot;
      best = i;
    }
  }
  return best;
}

const char* axisDirectionName(int index) {
  static const char* names[6] = {"+x", "-x", "+y", "-y", "+z", "-z"};
  return index >= 0 && index < 6 ? names[index] : "?";
}

json::Value draftToJson(const PartDraft& d) {
  const json::Value c = componentToJson(d.part);
  json::Value o = json::Value::object();
  for (const auto& [key, value] : c.members()) {
    if (key != "boxes") {
      o.set(key, value);
      continue;
    }
    MW_ASSERT(value.isArray() && value.size() == d.part.boxes.size(),
              "componentToJson writes one object per box");
    json::Value boxes = json::Value::array();
    for (size_t i = 0; i < value.size(); ++i) {
      json::Value b = value[i];
      if (!boxName(d, i).empty()) b.set("name", boxName(d, i));
      if (const auto& a = boxAccess(d, i)) {
        json::Value ao = json::Value::object();
        ao.set("dir", vecToJson(a->dir));
        ao.set("clearance", a->clearance);
        if (a->reach) ao.set("reach", *a->reach);
        b.set("access", std::move(ao));
      }
      boxes.push(std::move(b));
    }
    o.set("boxes", std::move(boxes));
  }
  return o;
}

Result<PartDraft> draftFromJson(const json::Value& v, const std::string& where) {
  auto c = parseComponent(v, where);
  if (!c) return c.status();
  PartDraft d;
  d.part = std::move(c).value();
  syncExtras(d);
  if (const json::Value* boxes = v.find("boxes"); boxes && boxes->isArray()) {
    for (size_t i = 0; i < boxes->size() && i < d.extras.size(); ++i) {
      const json::Value& b = (*boxes)[i];
      if (const json::Value* n = b.find("name"); n && n->isString()) d.extras[i].name = n->asString();
      if (const json::Value* a = b.find("access"); a && d.part.boxes[i].role == BoxRole::Port)
        d.extras[i].access = readAccess(*a);
    }
  }
  return d;
}

Result<PartDraft> readDraftFile(const std::string& path) {
  auto text = readFile(path, interchangeReadOptions());
  if (!text) return text.status();
  auto root = json::parse(*text);
  if (!root) return Status::badInput("'" + path + "': " + root.message());
  // The same `where` as the user library's reader (readComponentFile), so messages match.
  auto d = draftFromJson(*root, "component");
  if (!d) return Status::badInput("'" + path + "': " + d.message());
  return d;
}

PartDraft draftOf(const Component& c) {
  PartDraft d;
  d.part = c;
  syncExtras(d);
  return d;
}

std::string validateDraft(const PartDraft& d) {
  // Through the text, as a saved file would be read: what cannot be written (NaN) fails here too.
  auto root = json::parse(json::write(draftToJson(d)));
  if (!root) return "the part cannot be written: " + root.message();
  auto c = parseComponent(*root, "component");
  return c ? std::string() : c.message();
}

ProblemSite problemSite(const std::string& message) {
  static const std::regex re(R"(: (boxes|fasteners)\[([0-9]+)\])");
  std::smatch m;
  ProblemSite p;
  if (std::regex_search(message, m, re)) {
    p.kind = m[1] == "boxes" ? 1 : 2;
    p.index = std::stoi(m[2]);
  }
  return p;
}

const std::vector<FastenerPreset>& fastenerPresets() {
  static const std::vector<FastenerPreset> presets = {
      {"M2", 2.0, 6.0}, {"M2.5", 2.5, 8.0}, {"M3", 3.0, 8.0}, {"M4", 4.0, 10.0}};
  return presets;
}

Fastener presetFastener(const PartDraft& d, int preset, size_t box) {
  const auto& presets = fastenerPresets();
  MW_ASSERT(preset >= 0 && size_t(preset) < presets.size(), "presetFastener: no such preset");
  MW_ASSERT(box < d.part.boxes.size(), "presetFastener: no such box");
  const FastenerPreset& p = presets[size_t(preset)];
  const Aabb& b = d.part.boxes[box].box;
  int onBox = 0; // screws whose head is over this box's top
  for (const Fastener& f : d.part.fasteners)
    if (f.head.x() >= b.lo.x() && f.head.x() <= b.hi.x() && f.head.y() >= b.lo.y() && f.head.y() <= b.hi.y())
      ++onBox;
  // A head's width (about 2 diameters for pan heads) from each edge, or the middle of a narrow box.
  const double inset = 2.0 * p.diameter;
  auto at = [&](int axis, bool high) {
    const double lo = b.lo[axis], hi = b.hi[axis];
    if (hi - lo <= 2.0 * inset) return 0.5 * (lo + hi);
    return high ? hi - inset : lo + inset;
  };
  static const int corners[4][2] = {{0, 0}, {1, 1}, {1, 0}, {0, 1}}; // diagonal pairs first
  const int k = onBox % 4;
  Fastener f;
  f.head = Vec3(at(0, corners[k][0] != 0), at(1, corners[k][1] != 0), b.hi.z());
  f.dir = Vec3(0, 0, -1);
  f.length = p.length;
  f.radius = 0.5 * p.diameter;
  return f;
}

AccessDraft defaultAccess(const PartDraft& d, size_t box) {
  MW_ASSERT(box < d.part.boxes.size(), "defaultAccess: no such box");
  Aabb all;
  for (const auto& b : d.part.boxes) all.extend(b.box);
  const Aabb& b = d.part.boxes[box].box;
  AccessDraft a;
  double best = 1e300;
  for (int i = 0; i < 6; ++i) {
    const int k = i / 2;
    const double gap = i % 2 == 0 ? all.hi[k] - b.hi[k] : b.lo[k] - all.lo[k];
    if (gap < best - 1e-9) {
      best = gap;
      a.dir = axisDirection(i);
    }
  }
  return a;
}

PartDraft newPartDraft(const std::string& id) {
  PartDraft d;
  d.part.id = id;
  d.part.name = "My part";
  d.part.category = "board";
  d.part.mount = true;
  d.part.rotations = RotationSet::Z4;
  ComponentBox board;
  board.box = Aabb(Vec3(-25, -15, 0), Vec3(25, 15, 1.6));
  addBox(d, board);
  setBoxName(d, 0, "board");
  return d;
}

} // namespace mw::ui
