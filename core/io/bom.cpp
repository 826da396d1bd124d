#include "core/io/bom.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace mw {
namespace {

// Sizes are compared and printed at 0.1 mm.
double tenth(double v) { return std::round(v * 10.0) / 10.0; }

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", tenth(v));
  return buf;
}

// "battery_2" -> "battery" (the suffix the app gives copies), else the id.
std::string baseId(const std::string& id) {
  const size_t u = id.rfind('_');
  if (u == std::string::npos || u == 0 || u + 1 >= id.size()) return id;
  for (size_t i = u + 1; i < id.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(id[i]))) return id;
  return id.substr(0, u);
}

bool sameVec(const Vec3& a, const Vec3& b) { return (a - b).cwiseAbs().maxCoeff() < 1e-6; }

bool samePart(const Component& a, const Component& b) {
  if (a.name != b.name || a.boxes.size() != b.boxes.size() || a.fasteners.size() != b.fasteners.size() ||
      a.mount != b.mount)
    return false;
  for (size_t i = 0; i < a.boxes.size(); ++i)
    if (a.boxes[i].role != b.boxes[i].role || !sameVec(a.boxes[i].box.lo, b.boxes[i].box.lo) ||
        !sameVec(a.boxes[i].box.hi, b.boxes[i].box.hi))
      return false;
  for (size_t i = 0; i < a.fasteners.size(); ++i) {
    const Fastener &f = a.fasteners[i], &g = b.fasteners[i];
    if (!sameVec(f.head, g.head) || !sameVec(f.dir, g.dir) || std::abs(f.length - g.length) > 1e-6 ||
        std::abs(f.radius - g.radius) > 1e-6)
      return false;
  }
  return true;
}

void addScrew(std::vector<BomScrew>& v, double diameter, double length, int count) {
  diameter = tenth(diameter);
  length = tenth(length);
  for (auto& s : v)
    if (s.diameter == diameter && s.length == length) {
      s.count += count;
      return;
    }
  v.push_back(BomScrew{diameter, length, count});
  std::sort(v.begin(), v.end(), [](const BomScrew& a, const BomScrew& b) {
    return a.diameter != b.diameter ? a.diameter < b.diameter : a.length < b.length;
  });
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string screwList(const std::vector<BomScrew>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : "; ") + std::to_string(s.count) + " x " + s.size();
  return out;
}

} // namespace

std::string BomScrew::size() const { return "M" + number(diameter) + " x " + number(length); }

BillOfMaterials billOfMaterials(const Device& dev) {
  BillOfMaterials bom;
  std::vector<int> lineOf(dev.components.size(), -1);
  for (size_t c = 0; c < dev.components.size(); ++c) {
    const Component& comp = dev.components[c];
    int line = -1;
    for (size_t k = 0; k < c && line < 0; ++k)
      if (samePart(dev.components[k], comp)) line = lineOf[k];
    if (line < 0) {
      BomLine l;
      l.part = baseId(comp.id);
      l.name = comp.name.empty() ? comp.id : comp.name;
      l.category = comp.category;
      bom.lines.push_back(l);
      line = int(bom.lines.size()) - 1;
    }
    lineOf[c] = line;
    BomLine& l = bom.lines[size_t(line)];
    l.ids.push_back(comp.id);
    for (const Fastener& f : comp.fasteners) {
      addScrew(l.screws, 2.0 * f.radius, f.length, 1);
      addScrew(bom.screws, 2.0 * f.radius, f.length, 1);
    }
  }
  bom.lids = int(dev.enclosure.lidFaces().size());
  return bom;
}

std::string bomCsv(const BillOfMaterials& bom) {
  std::string out = "part,name,category,count,screws,ids\n";
  for (const BomLine& l : bom.lines) {
    std::string ids;
    for (const auto& id : l.ids) ids += (ids.empty() ? "" : " ") + id;
    out += csvField(l.part) + "," + csvField(l.name) + "," + csvField(l.category) + "," +
           std::to_string(l.count()) + "," + csvField(screwList(l.screws)) + "," + csvField(ids) + "\n";
  }
  for (const BomScrew& s : bom.screws)
    out += "screw," + csvField(s.size() + " screw") + ",fastener," + std::to_string(s.count) + ",,\n";
  out += "enclosure,printed enclosure with its mounts,printed,1,,\n";
  if (bom.lids > 0) out += "lid,printed lid,printed," + std::to_string(bom.lids) + ",,\n";
  return out;
}

} // namespace mw
