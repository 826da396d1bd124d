#include "core/io/device_io.h"

#include "core/geometry/signed_distance.h"
#include "core/io/file_io.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace mw {

ReadFileOptions interchangeReadOptions() {
  ReadFileOptions o;
  o.maxBytes = 32u * 1024 * 1024;
  return o;
}

namespace {

// Field access with messages that name the path of the field.
class Field {
public:
  Field(const json::Value& v, std::string path) : v_(v), path_(std::move(path)) {}
  const json::Value& value() const { return v_; }
  const std::string& path() const { return path_; }

  Status fail(const std::string& what) const { return Status::badInput(path_ + ": " + what); }

  Status need(const char* key, const json::Value*& out) const {
    out = v_.find(key);
    if (!out) return Status::badInput(path_ + ": missing required key '" + key + "'");
    return Status::ok();
  }
  std::string child(const char* key) const { return path_.empty() ? key : path_ + "." + key; }
  std::string index(size_t i) const { return path_ + "[" + std::to_string(i) + "]"; }

private:
  const json::Value& v_;
  std::string path_;
};

Status typeError(const std::string& path, const char* want, const json::Value& got) {
  return Status::badInput(path + ": expected " + want + ", got " + json::typeName(got.type()));
}

Status readNumber(const json::Value& v, const std::string& path, double& out) {
  if (!v.isNumber()) return typeError(path, "a number", v);
  out = v.asNumber();
  if (!std::isfinite(out))
    return Status::badInput(path + ": must be a finite number (NaN and Infinity are not allowed)");
  return Status::ok();
}

Status readVec(const json::Value& v, const std::string& path, Vec3& out) {
  if (!v.isArray()) return typeError(path, "an array of 3 numbers", v);
  if (v.size() != 3) return Status::badInput(path + ": expected 3 numbers, got " + std::to_string(v.size()));
  for (size_t i = 0; i < 3; ++i) {
    Status s = readNumber(v[i], path + "[" + std::to_string(i) + "]", out[Eigen::Index(i)]);
    if (!s) return s;
  }
  return Status::ok();
}

Status readMat(const json::Value& v, const std::string& path, Mat3& out) {
  if (!v.isArray() || v.size() != 3)
    return Status::badInput(path + ": expected a 3x3 matrix (3 rows of 3 numbers)");
  for (size_t i = 0; i < 3; ++i) {
    Vec3 row;
    Status s = readVec(v[i], path + "[" + std::to_string(i) + "]", row);
    if (!s) return s;
    out.row(Eigen::Index(i)) = row.transpose();
  }
  return Status::ok();
}

Status readString(const json::Value& v, const std::string& path, std::string& out) {
  if (!v.isString()) return typeError(path, "a string", v);
  out = v.asString();
  return Status::ok();
}

Status readBool(const json::Value& v, const std::string& path, bool& out) {
  if (!v.isBool()) return typeError(path, "true or false", v);
  out = v.asBool();
  return Status::ok();
}

Status readPoints(const json::Value& v, const std::string& path, std::vector<Vec3>& out, size_t minCount) {
  if (!v.isArray()) return typeError(path, "an array of [x, y, z] points", v);
  out.resize(v.size());
  for (size_t i = 0; i < v.size(); ++i) {
    Status s = readVec(v[i], path + "[" + std::to_string(i) + "]", out[i]);
    if (!s) return s;
  }
  if (out.size() < minCount)
    return Status::badInput(path + ": needs at least " + std::to_string(minCount) + " points, got " +
                            std::to_string(out.size()));
  return Status::ok();
}

#define MW_TRY(expr)                                                                                         \
  do {                                                                                                       \
    Status s_ = (expr);                                                                                      \
    if (!s_) return s_;                                                                                      \
  } while (0)

Result<Enclosure> parseEnclosure(const json::Value& v, const std::string& path) {
  if (!v.isObject()) return typeError(path, "an object", v);
  Field f(v, path);
  const json::Value *hullV, *thickV;
  MW_TRY(f.need("hull", hullV));
  MW_TRY(f.need("wall_thickness", thickV));
  std::vector<Vec3> hull;
  MW_TRY(readPoints(*hullV, f.child("hull"), hull, 4));
  double thick;
  MW_TRY(readNumber(*thickV, f.child("wall_thickness"), thick));
  std::vector<Vec3> lids;
  if (const auto* l = v.find("lids")) MW_TRY(readPoints(*l, f.child("lids"), lids, 0));
  std::vector<std::vector<Vec3>> keepouts;
  if (const auto* k = v.find("keepouts")) {
    const std::string kp = f.child("keepouts");
    if (!k->isArray()) return typeError(kp, "an array of {\"hull\": [...]} objects", *k);
    for (size_t i = 0; i < k->size(); ++i) {
      const json::Value& x = (*k)[i];
      const std::string xp = kp + "[" + std::to_string(i) + "]";
      if (!x.isObject()) return typeError(xp, "an object with a 'hull'", x);
      const json::Value* h;
      MW_TRY(Field(x, xp).need("hull", h));
      keepouts.emplace_back();
      MW_TRY(readPoints(*h, xp + ".hull", keepouts.back(), 4));
    }
  }
  return Enclosure::build(std::move(hull), thick, std::move(lids), std::move(keepouts));
}

// Spec rule 6's access object on a port box: dir one of the six axes, clearance and reach >= 0.
Status readAccess(const json::Value& v, const std::string& path, Access& out) {
  if (!v.isObject())
    return typeError(path, "an object {\"dir\": [...], \"clearance\": mm, \"reach\": mm}", v);
  const json::Value* d;
  MW_TRY(Field(v, path).need("dir", d));
  MW_TRY(readVec(*d, path + ".dir", out.dir));
  int axis = 0, nonzero = 0;
  for (int a = 0; a < 3; ++a)
    if (std::abs(out.dir[a]) > 1e-9) {
      ++nonzero;
      axis = a;
    }
  if (nonzero != 1 || std::abs(std::abs(out.dir[axis]) - 1.0) >= 1e-9)
    return Status::badInput(path +
                            ".dir: must be one of the component's six axis directions, e.g. [0, -1, 0]");
  out.dir = Vec3::Unit(axis) * (out.dir[axis] > 0 ? 1.0 : -1.0);
  if (const auto* c = v.find("clearance")) {
    MW_TRY(readNumber(*c, path + ".clearance", out.clearance));
    if (out.clearance < 0) return Status::badInput(path + ".clearance: must not be negative");
  }
  if (const auto* r = v.find("reach")) {
    double reach;
    MW_TRY(readNumber(*r, path + ".reach", reach));
    if (reach < 0) return Status::badInput(path + ".reach: must not be negative");
    out.reach = reach;
  }
  return Status::ok();
}

// The "balance" extension key (core/model/balance_goal.h).
Result<BalanceGoal> parseBalance(const json::Value& v) {
  if (!v.isObject()) return typeError("balance", "an object", v);
  BalanceGoal g;
  const json::Value* t;
  MW_TRY(Field(v, "balance").need("target", t));
  MW_TRY(readVec(*t, "balance.target", g.target));
  if (const auto* a = v.find("axes")) {
    MW_TRY(readVec(*a, "balance.axes", g.axes));
    if ((g.axes.array() < 0).any()) return Status::badInput("balance.axes: weights must not be negative");
    if (g.axes.maxCoeff() <= 0) return Status::badInput("balance.axes: at least one weight must be positive");
  }
  if (const auto* w = v.find("weight")) {
    MW_TRY(readNumber(*w, "balance.weight", g.weight));
    if (!(g.weight > 0)) return Status::badInput("balance.weight: must be positive");
  }
  return g;
}

std::string where(size_t i, const std::string& id) {
  return "components[" + std::to_string(i) + "] '" + id + "'";
}

} // namespace

Result<Component> parseComponent(const json::Value& v, const std::string& path) {
  if (!v.isObject()) return typeError(path, "an object", v);
  Component c;
  Field f(v, path);
  const json::Value* idV;
  MW_TRY(f.need("id", idV));
  MW_TRY(readString(*idV, f.child("id"), c.id));
  if (c.id.empty()) return f.fail("id must not be empty");
  const std::string p = path + " '" + c.id + "'";

  const json::Value* boxesV;
  MW_TRY(Field(v, p).need("boxes", boxesV));
  if (!boxesV->isArray()) return typeError(p + ": boxes", "an array", *boxesV);
  if (boxesV->size() == 0) return Status::badInput(p + ": boxes: a component needs at least one box");
  for (size_t i = 0; i < boxesV->size(); ++i) {
    const json::Value& b = (*boxesV)[i];
    std::string bp = p + ": boxes[" + std::to_string(i) + "]";
    if (!b.isObject()) return typeError(bp, "an object", b);
    Field bf(b, bp);
    const json::Value *mn, *mx;
    MW_TRY(bf.need("min", mn));
    MW_TRY(bf.need("max", mx));
    ComponentBox box;
    MW_TRY(readVec(*mn, bp + ".min", box.box.lo));
    MW_TRY(readVec(*mx, bp + ".max", box.box.hi));
    if ((box.box.hi.array() <= box.box.lo.array()).any())
      return Status::badInput(bp + ".max: must exceed min on every axis");
    if (const auto* r = b.find("role")) {
      std::string role;
      MW_TRY(readString(*r, bp + ".role", role));
      if (role == "port")
        box.role = BoxRole::Port;
      else if (role == "body")
        box.role = BoxRole::Body;
      else
        return Status::badInput(bp + ".role: expected \"body\" or \"port\", got \"" + role + "\"");
    }
    // An extension key (unknown to the format, so not an error when it is not a string).
    if (const auto* n = b.find("name"); n && n->isString()) box.name = n->asString();
    if (const auto* acc = b.find("access")) {
      if (box.role != BoxRole::Port)
        return Status::badInput(bp + ".access: only a box with role \"port\" may have access");
      box.access.emplace();
      MW_TRY(readAccess(*acc, bp + ".access", *box.access));
    }
    c.boxes.push_back(box);
  }

  if (const auto* fv = v.find("fasteners")) {
    if (!fv->isArray()) return typeError(p + ": fasteners", "an array", *fv);
    for (size_t i = 0; i < fv->size(); ++i) {
      const json::Value& x = (*fv)[i];
      std::string fp = p + ": fasteners[" + std::to_string(i) + "]";
      if (!x.isObject()) return typeError(fp, "an object", x);
      Field ff(x, fp);
      const json::Value *h, *d, *l, *r;
      MW_TRY(ff.need("head", h));
      MW_TRY(ff.need("dir", d));
      MW_TRY(ff.need("length", l));
      MW_TRY(ff.need("radius", r));
      Fastener fs;
      MW_TRY(readVec(*h, fp + ".head", fs.head));
      MW_TRY(readVec(*d, fp + ".dir", fs.dir));
      MW_TRY(readNumber(*l, fp + ".length", fs.length));
      MW_TRY(readNumber(*r, fp + ".radius", fs.radius));
      if (fs.dir.norm() < 1e-9) return Status::badInput(fp + ".dir: must not be zero");
      fs.dir.normalize();
      if (fs.length <= 0)
        return Status::badInput(fp +
                                ".length: must be positive (a zero-length fastener cannot hold anything)");
      if (fs.radius <= 0) return Status::badInput(fp + ".radius: must be positive");
      // A screw that touches none of its part's boxes holds nothing: a slip in the numbers.
      const Shape capsule = Shape::makeCapsule(fs.head, fs.tip(), fs.radius);
      if (std::none_of(c.boxes.begin(), c.boxes.end(), [&](const ComponentBox& b) {
            return signedDistance(Shape::makeBox(b.box), capsule) <= 1e-9;
          }))
        return Status::badInput(fp + ": outside every box of the part (a fastener must touch or pass "
                                     "through one of them)");
      c.fasteners.push_back(fs);
    }
  }
  if (const auto* m = v.find("mount")) MW_TRY(readBool(*m, p + ": mount", c.mount));
  if (const auto* s = v.find("slide")) {
    std::string sp = p + ": slide";
    if (!s->isObject()) return typeError(sp, "an object", *s);
    Field sf(*s, sp);
    const json::Value *d, *l;
    MW_TRY(sf.need("dir", d));
    MW_TRY(sf.need("length", l));
    Slide sl;
    MW_TRY(readVec(*d, sp + ".dir", sl.dir));
    MW_TRY(readNumber(*l, sp + ".length", sl.length));
    if (sl.dir.norm() < 1e-9) return Status::badInput(sp + ".dir: must not be zero");
    sl.dir.normalize();
    if (sl.length <= 0) return Status::badInput(sp + ".length: must be positive");
    c.slide = sl;
  }
  if (const auto* r = v.find("rotations")) {
    std::string name;
    MW_TRY(readString(*r, p + ": rotations", name));
    if (!parseRotationSet(name, c.rotations))
      return Status::badInput(p + ": rotations: expected \"axis24\", \"z4\" or \"none\", got \"" + name +
                              "\"");
  }
  if (const auto* l = v.find("lock")) {
    std::string lp = p + ": lock";
    if (!l->isObject()) return typeError(lp, "an object", *l);
    const char* axes[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a)
      if (const auto* x = l->find(axes[a])) {
        double val;
        MW_TRY(readNumber(*x, lp + "." + axes[a], val));
        (a == 0 ? c.lock.x : a == 1 ? c.lock.y : c.lock.z) = val;
      }
    if (const auto* r = l->find("rotation")) {
      Mat3 m;
      MW_TRY(readMat(*r, lp + ".rotation", m));
      int idx = axisRotationIndex(m);
      if (idx < 0)
        return Status::badInput(lp + ".rotation: must be a proper rotation that maps axes to axes");
      if (!isAllowed(c.rotations, idx))
        return Status::badInput(lp + ".rotation: not in the component's allowed set '" +
                                std::string(rotationSetName(c.rotations)) + "'");
      c.lock.rotation = idx;
    }
  }
  if (const auto* m = v.find("mass_g")) {
    double g;
    MW_TRY(readNumber(*m, p + ": mass_g", g));
    if (!(g > 0)) return Status::badInput(p + ": mass_g: must be a positive number of grams");
    c.massGrams = g;
  }
  if (const auto* n = v.find("name"); n && n->isString()) c.name = n->asString();
  if (const auto* n = v.find("category"); n && n->isString()) c.category = n->asString();
  if (const auto* n = v.find("source"); n && n->isString()) c.source = n->asString();
  // Our extension (core/model/component.h): how the real part is held.
  if (const auto* h = v.find("holding")) {
    if (!h->isString() || !parseHolding(h->asString(), c.holding))
      return Status::badInput(p + ": holding: expected auto, screws, panel, clip, cradle or wedge");
    if (c.holding == Holding::Screws && (c.fasteners.empty() || !c.mount))
      return Status::badInput(p + ": holding: \"screws\" needs fasteners and \"mount\": true");
    if (c.holding == Holding::Panel && !c.hasAccess())
      return Status::badInput(p + ": holding: \"panel\" needs a port box with access (the part it passes "
                                  "through the wall)");
    if ((c.holding == Holding::Clip || c.holding == Holding::Cradle) && (!c.mount || !c.fasteners.empty()))
      return Status::badInput(p + ": holding: \"" + std::string(holdingName(c.holding)) +
                              "\" is for a part with \"mount\": true and no fasteners");
  }
  return c;
}

Result<Device> parseDevice(const json::Value& root) {
  if (!root.isObject()) return typeError("device", "a JSON object", root);
  Field f(root, "");
  const json::Value* fmt;
  MW_TRY(Field(root, "device").need("format", fmt));
  if (!fmt->isString() || fmt->asString() != "device/1")
    return Status::badInput("format: expected \"device/1\"" +
                            std::string(fmt->isString() ? ", got \"" + fmt->asString() + "\"" : ""));
  Device d;
  if (const auto* n = root.find("name")) MW_TRY(readString(*n, "name", d.name));
  const json::Value *encV, *compsV;
  MW_TRY(Field(root, "device").need("enclosure", encV));
  MW_TRY(Field(root, "device").need("components", compsV));
  auto enc = parseEnclosure(*encV, "enclosure");
  if (!enc) return enc.status();
  d.enclosure = std::move(enc).value();
  if (const auto* m = root.find("margin")) {
    MW_TRY(readNumber(*m, "margin", d.margin));
    if (d.margin < 0) return Status::badInput("margin: must not be negative");
  }
  if (!compsV->isArray()) return typeError("components", "an array", *compsV);
  std::set<std::string> ids;
  for (size_t i = 0; i < compsV->size(); ++i) {
    auto c = parseComponent((*compsV)[i], "components[" + std::to_string(i) + "]");
    if (!c) return c.status();
    if (!ids.insert(c->id).second)
      return Status::badInput("components[" + std::to_string(i) + "].id: duplicate id '" + c->id + "'");
    d.components.push_back(std::move(c).value());
  }
  if (const auto* b = root.find("balance")) {
    auto g = parseBalance(*b);
    if (!g) return g.status();
    d.balance = *g;
  }
  (void)where;
  return d;
}

Result<Device> readDeviceFile(const std::string& path) {
  auto text = readFile(path, interchangeReadOptions());
  if (!text) return text.status();
  auto root = json::parse(*text);
  if (!root) return Status::badInput("'" + path + "': " + root.message());
  auto d = parseDevice(*root);
  if (!d) return Status::error(d.status().kind(), "'" + path + "': " + d.message());
  return d;
}

json::Value vecToJson(const Vec3& v) {
  json::Value a = json::Value::array();
  for (int i = 0; i < 3; ++i) a.push(v[i]);
  return a;
}

json::Value matToJson(const Mat3& m) {
  json::Value a = json::Value::array();
  for (int i = 0; i < 3; ++i) a.push(vecToJson(m.row(i).transpose()));
  return a;
}

json::Value componentToJson(const Component& c) {
  json::Value o = json::Value::object();
  o.set("id", c.id);
  if (!c.name.empty()) o.set("name", c.name);
  if (!c.category.empty()) o.set("category", c.category);
  if (!c.source.empty()) o.set("source", c.source);
  if (c.holding != Holding::Auto) o.set("holding", holdingName(c.holding));
  if (c.massGrams) o.set("mass_g", *c.massGrams);
  json::Value boxes = json::Value::array();
  for (const auto& b : c.boxes) {
    json::Value bo = json::Value::object();
    bo.set("min", vecToJson(b.box.lo));
    bo.set("max", vecToJson(b.box.hi));
    if (b.role == BoxRole::Port) bo.set("role", "port");
    if (!b.name.empty()) bo.set("name", b.name);
    if (b.access) {
      json::Value ao = json::Value::object();
      ao.set("dir", vecToJson(b.access->dir));
      ao.set("clearance", b.access->clearance);
      if (b.access->reach) ao.set("reach", *b.access->reach);
      bo.set("access", std::move(ao));
    }
    boxes.push(std::move(bo));
  }
  o.set("boxes", std::move(boxes));
  json::Value fs = json::Value::array();
  for (const auto& f : c.fasteners) {
    json::Value fo = json::Value::object();
    fo.set("head", vecToJson(f.head));
    fo.set("dir", vecToJson(f.dir));
    fo.set("length", f.length);
    fo.set("radius", f.radius);
    fs.push(std::move(fo));
  }
  o.set("fasteners", std::move(fs));
  o.set("mount", c.mount);
  if (c.slide) {
    json::Value so = json::Value::object();
    so.set("dir", vecToJson(c.slide->dir));
    so.set("length", c.slide->length);
    o.set("slide", std::move(so));
  }
  o.set("rotations", rotationSetName(c.rotations));
  if (c.lock.any()) {
    json::Value lo = json::Value::object();
    if (c.lock.x) lo.set("x", *c.lock.x);
    if (c.lock.y) lo.set("y", *c.lock.y);
    if (c.lock.z) lo.set("z", *c.lock.z);
    if (c.lock.rotation) lo.set("rotation", matToJson(axisRotation(*c.lock.rotation).matrix()));
    o.set("lock", std::move(lo));
  }
  return o;
}

json::Value deviceToJson(const Device& d) {
  json::Value o = json::Value::object();
  o.set("format", "device/1");
  o.set("name", d.name);
  json::Value enc = json::Value::object();
  json::Value hull = json::Value::array();
  for (const auto& p : d.enclosure.hullPoints()) hull.push(vecToJson(p));
  enc.set("hull", std::move(hull));
  enc.set("wall_thickness", d.enclosure.wallThickness());
  json::Value lids = json::Value::array();
  for (const auto& l : d.enclosure.lidNormals()) lids.push(vecToJson(l));
  enc.set("lids", std::move(lids));
  if (!d.enclosure.keepouts().empty()) {
    json::Value ks = json::Value::array();
    for (const auto& k : d.enclosure.keepouts()) {
      json::Value ko = json::Value::object();
      json::Value pts = json::Value::array();
      for (const auto& p : k.points) pts.push(vecToJson(p));
      ko.set("hull", std::move(pts));
      ks.push(std::move(ko));
    }
    enc.set("keepouts", std::move(ks));
  }
  o.set("enclosure", std::move(enc));
  o.set("margin", d.margin);
  json::Value comps = json::Value::array();
  for (const auto& c : d.components) comps.push(componentToJson(c));
  o.set("components", std::move(comps));
  if (d.balance) {
    json::Value b = json::Value::object();
    b.set("target", vecToJson(d.balance->target));
    b.set("axes", vecToJson(d.balance->axes));
    b.set("weight", d.balance->weight);
    o.set("balance", std::move(b));
  }
  return o;
}

Result<Design> parseDesign(const json::Value& root, const Device& device) {
  if (!root.isObject()) return typeError("design", "a JSON object", root);
  const json::Value* fmt;
  MW_TRY(Field(root, "design").need("format", fmt));
  if (!fmt->isString() || fmt->asString() != "design/1")
    return Status::badInput("format: expected \"design/1\"" +
                            std::string(fmt->isString() ? ", got \"" + fmt->asString() + "\"" : ""));
  Design d;
  d.mounts.resize(device.components.size());
  if (const auto* n = root.find("device"); n && n->isString()) d.device = n->asString();
  const json::Value* pl;
  MW_TRY(Field(root, "design").need("placements", pl));
  if (!pl->isArray()) return typeError("placements", "an array", *pl);
  for (size_t i = 0; i < pl->size(); ++i) {
    const json::Value& q = (*pl)[i];
    std::string qp = "placements[" + std::to_string(i) + "]";
    if (!q.isObject()) return typeError(qp, "an object", q);
    Field qf(q, qp);
    const json::Value *idV, *posV, *rotV, *pathV;
    MW_TRY(qf.need("id", idV));
    std::string id;
    MW_TRY(readString(*idV, qp + ".id", id));
    int c = device.indexOf(id);
    if (c < 0) return Status::badInput(qp + ".id: unknown component '" + id + "' (not in the device)");
    qp += " '" + id + "'";
    Field qf2(q, qp);
    MW_TRY(qf2.need("position", posV));
    MW_TRY(qf2.need("rotation", rotV));
    MW_TRY(qf2.need("path", pathV));
    Placement p;
    p.component = c;
    MW_TRY(readVec(*posV, qp + ".position", p.position));
    MW_TRY(readMat(*rotV, qp + ".rotation", p.rotationMatrix));
    p.rotation = axisRotationIndex(p.rotationMatrix);
    MW_TRY(readPoints(*pathV, qp + ".path", p.path, 2));
    d.placements.push_back(std::move(p));
  }
  if (const auto* mv = root.find("mounts")) {
    if (!mv->isArray()) return typeError("mounts", "an array", *mv);
    for (size_t i = 0; i < mv->size(); ++i) {
      const json::Value& m = (*mv)[i];
      std::string mp = "mounts[" + std::to_string(i) + "]";
      if (!m.isObject()) return typeError(mp, "an object", m);
      Field mf(m, mp);
      const json::Value *ownerV, *piecesV;
      MW_TRY(mf.need("owner", ownerV));
      MW_TRY(mf.need("pieces", piecesV));
      std::string owner;
      MW_TRY(readString(*ownerV, mp + ".owner", owner));
      int c = device.indexOf(owner);
      if (c < 0) return Status::badInput(mp + ".owner: unknown component '" + owner + "'");
      if (!piecesV->isArray()) return typeError(mp + ".pieces", "an array", *piecesV);
      for (size_t k = 0; k < piecesV->size(); ++k) {
        std::string pp = mp + ".pieces[" + std::to_string(k) + "]";
        std::vector<Vec3> pts;
        MW_TRY(readPoints((*piecesV)[k], pp, pts, 4));
        auto poly = Polytope::fromPoints(pts);
        if (!poly) return Status::badInput(pp + ": " + poly.message());
        MountPiece piece;
        piece.solid = std::move(poly).value();
        d.mounts[size_t(c)].pieces.push_back(std::move(piece));
      }
    }
  }
  if (const auto* st = root.find("stats"); st && st->isObject()) {
    if (const auto* x = st->find("valid"); x && x->isBool()) d.stats.valid = x->asBool();
    if (const auto* x = st->find("seconds"); x && x->isNumber()) d.stats.seconds = x->asNumber();
    if (const auto* x = st->find("cost"); x && x->isNumber()) d.stats.cost = x->asNumber();
    if (const auto* x = st->find("seed"); x && x->isNumber())
      d.stats.seed = uint64_t(std::max(0.0, x->asNumber()));
  }
  return d;
}

Result<Design> readDesignFile(const std::string& path, const Device& device) {
  auto text = readFile(path, interchangeReadOptions());
  if (!text) return text.status();
  auto root = json::parse(*text);
  if (!root) return Status::badInput("'" + path + "': " + root.message());
  auto d = parseDesign(*root, device);
  if (!d) return Status::badInput("'" + path + "': " + d.message());
  return d;
}

json::Value designToJson(const Design& design, const Device& device) {
  json::Value o = json::Value::object();
  o.set("format", "design/1");
  o.set("device", design.device.empty() ? device.name : design.device);
  json::Value pl = json::Value::array();
  for (const auto& p : design.placements) {
    json::Value q = json::Value::object();
    q.set("id", device.components[size_t(p.component)].id);
    q.set("position", vecToJson(p.position));
    q.set("rotation", matToJson(p.rotation >= 0 ? axisRotation(p.rotation).matrix() : p.rotationMatrix));
    json::Value path = json::Value::array();
    for (const auto& x : p.path) path.push(vecToJson(x));
    q.set("path", std::move(path));
    pl.push(std::move(q));
  }
  o.set("placements", std::move(pl));
  json::Value mounts = json::Value::array();
  for (size_t c = 0; c < design.mounts.size() && c < device.components.size(); ++c) {
    if (design.mounts[c].pieces.empty()) continue;
    json::Value m = json::Value::object();
    m.set("owner", device.components[c].id);
    json::Value pieces = json::Value::array();
    for (const auto& piece : design.mounts[c].pieces) {
      json::Value pts = json::Value::array();
      for (const auto& v : piece.solid.vertices) pts.push(vecToJson(v));
      pieces.push(std::move(pts));
    }
    m.set("pieces", std::move(pieces));
    mounts.push(std::move(m));
  }
  o.set("mounts", std::move(mounts));
  json::Value st = json::Value::object();
  st.set("valid", design.stats.valid);
  st.set("seconds", design.stats.seconds);
  st.set("cost", design.stats.cost);
  st.set("seed", design.stats.seed);
  if (design.stats.evaluations) st.set("evaluations", design.stats.evaluations);
  if (design.stats.threads > 0) st.set("threads", design.stats.threads);
  if (!design.stats.method.empty()) st.set("method", design.stats.method);
  if (design.stats.centerOfMass) {
    st.set("center_of_mass", vecToJson(*design.stats.centerOfMass));
    st.set("mass_g", design.stats.massGrams);
  }
  if (design.stats.balanceDistance) st.set("balance_distance", *design.stats.balanceDistance);
  if (design.stats.makerReady) { // `design --strict`: the maker-ready verdict and what failed
    st.set("maker_ready", *design.stats.makerReady);
    if (!design.stats.makerFailed.empty()) st.set("maker_failed", design.stats.makerFailed);
  }
  o.set("stats", std::move(st));
  return o;
}

Status writeDesignFile(const std::string& path, const Design& design, const Device& device) {
  return writeFileAtomic(path, json::write(designToJson(design, device)));
}

} // namespace mw
