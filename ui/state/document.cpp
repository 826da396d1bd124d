#include "ui/state/document.h"
#include "ui/state/enclosure_edit.h"

#include "core/io/device_io.h"
#include "core/io/file_io.h"
#include "core/io/json.h"
#include "core/io/mesh_import.h"
#ifdef MW_UI_WITH_EXPORT
#include "core/export/concave_import.h"
#endif
#include "core/model/rotation.h"
#include "core/plan/planner.h"
#include "ui/state/project_settings.h"

#include <sstream>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <set>

namespace mw::ui {
namespace {

namespace fs = std::filesystem;

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string designPathFor(const std::string& devicePath) {
  if (endsWith(devicePath, ".device.json"))
    return devicePath.substr(0, devicePath.size() - 12) + ".design.json";
  if (endsWith(devicePath, ".json")) return devicePath.substr(0, devicePath.size() - 5) + ".design.json";
  return devicePath + ".design.json";
}

std::string displayName(const std::string& path) {
  std::string n = fs::path(path).filename().string();
  for (const char* suf : {".design.json", ".device.json", ".json"})
    if (endsWith(n, suf)) return n.substr(0, n.size() - std::string(suf).size());
  return n;
}

Aabb innerBox(const Enclosure& e) {
  Aabb b;
  b.lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  b.hi = -b.lo;
  for (const auto& v : e.inner().vertices) {
    b.lo = b.lo.cwiseMin(v);
    b.hi = b.hi.cwiseMax(v);
  }
  return b;
}

// ---- Built-in enclosure shapes -----------------------------------------------------------------

struct Builtin {
  const char* id;
  const char* name;
};
const Builtin kBuiltins[] = {
    {"box", "Box"}, {"trapezoid", "Trapezoid"}, {"hexagonal_prism", "Hexagonal prism"}, {"owl", "Owl"}};

void ring(std::vector<Vec3>& pts, int n, double rx, double ry, double z, double phase = 0.0) {
  for (int i = 0; i < n; ++i) {
    const double a = phase + 2.0 * kPi * i / n;
    pts.emplace_back(rx * std::cos(a), ry * std::sin(a), z);
  }
}

// Hull points and lid normals of a built-in shape.
bool builtinShape(const std::string& id, std::vector<Vec3>& pts, std::vector<Vec3>& lids) {
  pts.clear();
  lids.clear();
  if (id == "box") {
    for (int i = 0; i < 8; ++i) pts.emplace_back(i & 1 ? 65 : -65, i & 2 ? 45 : -45, i & 4 ? 55 : 0);
    lids.emplace_back(0, 0, 1);
  } else if (id == "trapezoid") {
    for (int i = 0; i < 4; ++i) pts.emplace_back(i & 1 ? 70 : -70, i & 2 ? 50 : -50, 0);
    for (int i = 0; i < 4; ++i) pts.emplace_back(i & 1 ? 50 : -50, i & 2 ? 38 : -38, 60);
    lids.emplace_back(0, 0, 1);
  } else if (id == "hexagonal_prism") {
    ring(pts, 6, 65, 65, 0);
    ring(pts, 6, 65, 65, 55);
    lids.emplace_back(0, 0, 1);
  } else if (id == "owl") {
    // A round-bellied body, narrower head, two ear tufts; it opens at the flat bottom.
    ring(pts, 10, 48, 40, 0);
    ring(pts, 10, 58, 48, 35, kPi / 10);
    ring(pts, 10, 46, 38, 75);
    pts.emplace_back(-32, 0, 100);
    pts.emplace_back(32, 0, 100);
    pts.emplace_back(0, -20, 88);
    lids.emplace_back(0, 0, -1);
  } else {
    return false;
  }
  return true;
}

PartInfo builtinInfo(const Builtin& b) {
  PartInfo p;
  p.kind = PartKind::Enclosure;
  p.path = std::string("builtin:") + b.id;
  p.id = b.id;
  p.name = b.name;
  p.category = "enclosure";
  std::vector<Vec3> pts, lids;
  builtinShape(b.id, pts, lids);
  Vec3 lo = pts[0], hi = pts[0];
  for (const auto& q : pts) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  p.size = glm::vec3(float(hi.x() - lo.x()), float(hi.y() - lo.y()), float(hi.z() - lo.z()));
  return p;
}

Result<Enclosure> enclosureFromJson(const json::Value& root) {
  const json::Value* enc = root.find("enclosure");
  if (!enc) enc = &root;
  // parseDevice owns the enclosure rules: wrap it as a device with no components.
  json::Value dev = json::Value::object();
  dev.set("format", "device/1");
  dev.set("name", "enclosure");
  dev.set("enclosure", *enc);
  dev.set("components", json::Value::array());
  auto d = parseDevice(dev);
  if (!d) return d.status();
  return d->enclosure;
}

std::string uniqueId(const Device& d, const std::string& base) {
  std::string id = base.empty() ? std::string("part") : base;
  if (d.indexOf(id) < 0) return id;
  for (int k = 2;; ++k) {
    std::string c = id + "_" + std::to_string(k);
    if (d.indexOf(c) < 0) return c;
  }
}

} // namespace

std::vector<const Infeasibility*> Analysis::issuesOf(int component) const {
  std::vector<const Infeasibility*> out;
  for (const auto& i : report.issues)
    if (i.component == component || i.other == component) out.push_back(&i);
  return out;
}

Analysis analyze(const Document& doc) {
  Analysis a;
  if (!doc.device) return a;
  const auto t0 = std::chrono::steady_clock::now();
  a.design = realizeDesign(*doc.device, doc.state);
  a.design.device = doc.device->name;
  a.report = checkDesign(*doc.device, a.design);
  a.conflicts = a.report.componentsInConflict();
  a.valid = a.report.valid();
  a.design.stats.valid = a.valid;
  a.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return a;
}

std::string devicePathFor(const std::string& designPath) {
  if (endsWith(designPath, ".design.json"))
    return designPath.substr(0, designPath.size() - 12) + ".device.json";
  if (endsWith(designPath, ".json")) return designPath.substr(0, designPath.size() - 5) + ".device.json";
  return designPath + ".device.json";
}

std::string normalizeDesignPath(const std::string& path) {
  if (path.empty() || endsWith(path, ".design.json")) return path;
  if (endsWith(path, ".device.json")) return path.substr(0, path.size() - 12) + ".design.json";
  if (endsWith(path, ".json")) return path.substr(0, path.size() - 5) + ".design.json";
  return path + ".design.json";
}

Status designBelongsTo(const Design& design, const Device& device, const std::string& designPath) {
  if (!design.device.empty() && !device.name.empty() && design.device != device.name)
    return Status::badInput(designPath + ": device: the design is for device '" + design.device + "', not '" +
                            device.name + "'");
  if (design.placements.size() != device.components.size())
    return Status::badInput(designPath + ": placements: " + std::to_string(design.placements.size()) +
                            " for a device of " + std::to_string(device.components.size()) + " components");
  return Status::ok();
}

Result<Document> openDocument(const std::string& path) {
  auto text = readFile(path);
  if (!text) return text.status();
  auto root = json::parse(text.value());
  if (!root) return Status::badInput(path + ": " + root.message());
  const json::Value* fmt = root->isObject() ? root->find("format") : nullptr;
  const std::string format = fmt && fmt->isString() ? fmt->asString() : std::string();
  Document doc;
  std::error_code ec;
  if (format == "design/1") {
    // A design opened on purpose must have its own device: one that does not match is an error.
    std::string devPath = devicePathFor(path);
    if (!fs::exists(devPath, ec)) {
      const json::Value* name = root->find("device");
      if (name && name->isString())
        devPath = (fs::path(path).parent_path() / (name->asString() + ".json")).string();
    }
    auto dev = readDeviceFile(devPath);
    if (!dev) return Status::badInput("the device of design '" + path + "': " + dev.message());
    doc.device = std::make_shared<Device>(std::move(dev).value());
    auto des = parseDesign(root.value(), *doc.device);
    if (!des) return Status::badInput(path + ": " + des.message());
    if (Status st = designBelongsTo(des.value(), *doc.device, path); !st)
      return Status::badInput(st.message() + " (" + fs::path(devPath).filename().string() + ")");
    doc.state = stateFromDesign(*doc.device, des.value());
    doc.path = path;
  } else {
    auto dev = parseDevice(root.value());
    if (!dev) return Status::badInput(path + ": " + dev.message());
    doc.device = std::make_shared<Device>(std::move(dev).value());
    // The sibling design only when it is this device's: else the device opens alone, and says so.
    const std::string sibling = designPathFor(path);
    doc.state = initialState(*doc.device);
    if (fs::exists(sibling, ec)) {
      auto des = readDesignFile(sibling, *doc.device);
      Status fits = des ? designBelongsTo(des.value(), *doc.device, sibling) : des.status();
      if (fits) {
        doc.state = stateFromDesign(*doc.device, des.value());
        doc.path = sibling;
      } else {
        doc.openNotice = "not using " + fs::path(sibling).filename().string() + ": " + fits.message();
      }
    }
  }
  // The app's own settings (the maker-ready switch) from the project file; one that does not
  // parse leaves the defaults, and the notice says so.
  auto settings = readProjectSettings(projectSettingsPathFor(doc.path.empty() ? path : doc.path));
  if (!settings)
    doc.openNotice += (doc.openNotice.empty() ? "" : "; ") + std::string("not using ") + settings.message();
  else if (settings.value())
    doc.strict = settings.value()->strict;
  doc.name = doc.device->name.empty() ? displayName(path) : doc.device->name;
  doc.enclosureName = "from " + fs::path(path).filename().string();
  doc.syncFlags();
  return doc;
}

Status saveDocument(const Document& doc, const std::string& requested) {
  if (!doc.device) return Status::badInput("nothing to save: add an enclosure first");
  const std::string path = normalizeDesignPath(requested);
  Device dev = *doc.device;
  if (dev.name.empty()) dev.name = displayName(path);
  Design design = realizeDesign(dev, doc.state);
  design.device = dev.name;
  design.stats.valid = checkDesign(dev, design).valid();
  design.stats.method = "manual";
  const std::string devPath = devicePathFor(path);
  Status st = writeFileAtomic(devPath, json::write(deviceToJson(dev)));
  if (!st) return st;
  if (Status ps = writeProjectSettings(projectSettingsPathFor(path), ProjectSettings{doc.strict}); !ps)
    return ps;
  return writeDesignFile(path, design, dev);
}

void addBuiltinEnclosures(PartLibrary& lib) {
  // One palette entry per shape: a built-in shape the library already has a case of (the same
  // first word: "Owl" and "Owl", "Hexagonal prism" and "Hexagonal prism R62 x 70") is left out.
  auto firstWord = [](const std::string& name) {
    std::string w = name.substr(0, name.find(' '));
    for (char& c : w) c = char(std::tolower(static_cast<unsigned char>(c)));
    return w;
  };
  std::set<std::string> have;
  for (const auto& p : lib.parts)
    if (p.kind == PartKind::Enclosure) have.insert(firstWord(p.name));
  std::vector<PartInfo> b;
  for (const auto& e : kBuiltins)
    if (!have.count(firstWord(e.name))) b.push_back(builtinInfo(e));
  b.push_back(keepoutPaletteEntry()); // cuts a box out of the current enclosure
  lib.parts.insert(lib.parts.begin(), b.begin(), b.end());
}

Result<Enclosure> loadEnclosure(const std::string& path, std::string* name) {
  if (path.rfind("builtin:", 0) == 0) {
    const std::string id = path.substr(8);
    std::vector<Vec3> pts, lids;
    if (!builtinShape(id, pts, lids)) return Status::badInput("no built-in enclosure '" + id + "'");
    if (name)
      for (const auto& b : kBuiltins)
        if (id == b.id) *name = b.name;
    return Enclosure::build(pts, 2.0, lids);
  }
  if (isMeshPath(path)) {
    // 2 mm walls, the lid on the face pointing most up; keep-outs where a closed mesh is concave
    // (the same function as `mountwise import`).
#ifdef MW_UI_WITH_EXPORT
    auto enc = enclosureFromConcaveMesh(path);
#else
    auto enc = enclosureFromMesh(path);
#endif
    if (enc && name) *name = fs::path(path).stem().string();
    return enc;
  }
  auto text = readFile(path);
  if (!text) return text.status();
  auto root = json::parse(text.value());
  if (!root) return Status::badInput(path + ": " + root.message());
  if (!root->isObject()) return Status::badInput(path + ": not a JSON object");
  auto enc = enclosureFromJson(root.value());
  if (!enc) return Status::badInput(path + ": " + enc.message());
  if (name) {
    const json::Value* n = root->find("name");
    *name = n && n->isString() ? n->asString() : fs::path(path).stem().string();
  }
  return enc;
}

// Appends c with pose cs (locks applied) to dev and state, last in the assembly order; its index.
static int appendComponent(Device& dev, DesignState& state, Component c, const ComponentState& cs) {
  const int index = int(dev.components.size());
  dev.components.push_back(std::move(c));
  state.components.resize(dev.components.size());
  state.components[size_t(index)] = cs;
  applyLocks(dev, index, state.components[size_t(index)]);
  state.order.push_back(index);
  return index;
}

Result<int> addComponent(Document& doc, Component c, const glm::vec3& where) {
  if (!doc.device) return Status::badInput("Add an enclosure first: components go inside it");
  auto dev = std::make_shared<Device>(*doc.device);
  c.id = uniqueId(*dev, c.id);
  const Enclosure& enc = dev->enclosure;
  ComponentState cs;
  const auto choices = c.rotationChoices();
  cs.rotation = choices.empty() ? 0 : choices.front();
  // Inserted through the main lid, straight in.
  if (enc.mainLid() >= 0) {
    const Vec3 n = enc.faces()[size_t(enc.mainLid())].normal;
    approachAngles(-n, cs.alpha, cs.beta);
  }
  const Aabb local = axisRotation(cs.rotation).apply(c.insideBounds());
  const Aabb inner = innerBox(enc);
  const Vec3 target(where.x, where.y, where.z);
  Vec3 pos = target - 0.5 * (local.lo + local.hi);
  for (int k = 0; k < 3; ++k) {
    const double lo = inner.lo[k] - local.lo[k] + 0.5, hi = inner.hi[k] - local.hi[k] - 0.5;
    pos[k] = lo <= hi ? std::clamp(pos[k], lo, hi) : 0.5 * (lo + hi);
  }
  // Rest on the floor of the inner volume, or on the part it was dropped on (where.z above the
  // floor), as high as the inner volume allows.
  {
    const double floorZ = inner.lo.z() - local.lo.z() + 0.5;
    const double topZ = inner.hi.z() - local.hi.z() - 0.5;
    const double onZ = double(where.z) - local.lo.z();
    pos.z() = onZ > floorZ ? std::min(onZ, std::max(floorZ, topZ)) : floorZ;
  }
  // Not into a keep-out or its wall: pushed out along the shortest way, or refused.
  if (!enc.keepouts().empty()) {
    const Aabb world{local.lo + pos, local.hi + pos};
    Vec3 shift;
    int k = -1;
    if (!pushOutOfKeepouts(enc, world, inner, shift, k))
      return Status::badInput((c.name.empty() ? c.id : c.name) + " does not fit beside keep-out " +
                              std::to_string(k) + " there: drop it on free floor");
    if (k >= 0) {
      pos += shift;
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s pushed %.1f mm out of keep-out %d",
                    (c.name.empty() ? c.id : c.name).c_str(), shift.norm(), k);
      doc.dropNotice = buf;
    }
  }
  cs.position = pos;
  const int index = appendComponent(*dev, doc.state, std::move(c), cs);
  doc.device = std::move(dev);
  doc.syncFlags();
  return index;
}

Aabb innerBounds(const Enclosure& e) { return innerBox(e); }

Result<std::vector<int>> addComponentCopies(Document& doc, const std::vector<Component>& comps,
                                            const std::vector<ComponentState>& states, const Vec3& offset) {
  if (!doc.device) return Status::badInput("Add an enclosure first: components go inside it");
  if (comps.size() != states.size()) return Status::badInput("copies: one pose per component");
  auto dev = std::make_shared<Device>(*doc.device);
  const Aabb inner = innerBox(dev->enclosure);
  std::vector<int> added;
  for (size_t i = 0; i < comps.size(); ++i) {
    Component c = comps[i];
    c.id = uniqueId(*dev, c.id);
    c.lock.x.reset();
    c.lock.y.reset();
    c.lock.z.reset();
    ComponentState cs = states[i];
    const Aabb local = axisRotation(cs.rotation).apply(c.insideBounds());
    Vec3 pos = cs.position + offset;
    for (int k = 0; k < 3; ++k) {
      const double lo = inner.lo[k] - local.lo[k], hi = inner.hi[k] - local.hi[k];
      pos[k] = lo <= hi ? std::clamp(pos[k], lo, hi) : 0.5 * (lo + hi);
    }
    cs.position = pos;
    added.push_back(appendComponent(*dev, doc.state, std::move(c), cs));
  }
  doc.device = std::move(dev);
  doc.syncFlags();
  return added;
}

void setEnclosure(Document& doc, Enclosure enclosure, const std::string& name) {
  auto dev = doc.device ? std::make_shared<Device>(*doc.device) : std::make_shared<Device>();
  dev->enclosure = std::move(enclosure);
  if (dev->name.empty()) dev->name = doc.name == "Untitled" ? "my-device" : doc.name;
  doc.device = std::move(dev);
  doc.enclosureName = name;
  if (doc.state.components.size() != doc.device->components.size()) doc.state = initialState(*doc.device);
  doc.syncFlags();
}

Result<int> addPart(Document& doc, const PartInfo& part, const glm::vec3& where) {
  if (isKeepoutEntry(part)) { // cut out of the current enclosure, not a new one
    auto k = addKeepoutBox(doc, Vec3(where.x, where.y, where.z));
    if (!k) return k.status();
    doc.dropNotice = "keep-out " + std::to_string(k.value()) + " cut out of the enclosure";
    return -1;
  }
  if (part.kind == PartKind::Enclosure) {
    std::string name;
    auto enc = loadEnclosure(part.path, &name);
    if (!enc) return enc.status();
    setEnclosure(doc, std::move(enc).value(), name.empty() ? part.name : name);
    return -1;
  }
  auto text = readFile(part.path);
  if (!text) return text.status();
  auto root = json::parse(text.value());
  if (!root) return Status::badInput(part.path + ": " + root.message());
  auto c = parseComponent(root.value(), fs::path(part.path).filename().string());
  if (!c) return c.status();
  return addComponent(doc, std::move(c).value(), where);
}

Status planDocument(Document& doc, PlanOutcome& out) {
  out = PlanOutcome{};
  if (!doc.device) return Status::badInput("Add an enclosure first");
  if (doc.device->components.empty())
    return Status::badInput("Add components first: there is nothing to plan");
  const Device& dev = *doc.device;
  auto name = [&](int c) {
    if (c < 0 || size_t(c) >= dev.components.size()) return std::string("?");
    const Component& comp = dev.components[size_t(c)];
    return comp.name.empty() ? comp.id : comp.name;
  };
  DesignState state = doc.state;
  PlanResult r;
  const bool found = planState(dev, state, PlanOptions{}, &r);
  out.found = found;
  if (found) {
    doc.state = state;
    out.checkIssues = int(r.check.issues.size());
    out.summary =
        "Planned the assembly: " + std::to_string(r.steps.size()) + " parts, order and paths updated";
    if (out.checkIssues > 0)
      out.summary +=
          "; the check still reports " + std::to_string(out.checkIssues) + " issue(s) in the layout itself";
    return Status::ok();
  }
  std::string text = "No assembly plan: ";
  for (size_t i = 0; i < r.stuck.size(); ++i) {
    const StuckPart& p = r.stuck[i];
    out.stuck.push_back(p.component);
    if (i) text += "; ";
    text += name(p.component);
    if (p.noOrderHelps) {
      text += " is blocked by walls or mounts in every direction";
    } else if (!p.blockers.empty()) {
      text += " is blocked by ";
      for (size_t k = 0; k < p.blockers.size(); ++k)
        text += (k ? (k + 1 == p.blockers.size() ? " and " : ", ") : "") + name(p.blockers[k]);
    } else {
      text += " is stuck";
    }
  }
  if (r.stuck.empty())
    text +=
        r.explanation.empty() ? "the planner found none" : r.explanation.substr(0, r.explanation.find('\n'));
  out.summary = text;
  std::stringstream in(r.explanation);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.details.push_back(line);
  return Status::badInput(text);
}

DocumentServices defaultServices() {
  DocumentServices s;
  s.open = [](const std::string& p) { return openDocument(p); };
  s.save = [](Document& d, const std::string& p) { return saveDocument(d, p); };
  s.addPart = [](Document& d, const PartInfo& part, const glm::vec3& where) -> Status {
    auto r = addPart(d, part, where);
    return r ? Status::ok() : r.status();
  };
  s.plan = [](Document& d, PlanOutcome& out) { return planDocument(d, out); };
  return s;
}

} // namespace mw::ui
