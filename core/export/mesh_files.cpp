// TriangleMesh utilities and the file formats of the export: binary STL and 3MF (an OPC zip of
// XML, written with stored entries so that no compression library is needed). No CGAL here.
#include "core/export/printable_export.h"

#include "core/base/crc32.h"
#include "core/base/format.h"
#include "core/io/file_io.h"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>
#include <numeric>
#include <tuple>

namespace mw {

// ---- TriangleMesh ----------------------------------------------------------------------------

Aabb TriangleMesh::bounds() const {
  Aabb b;
  for (const auto& v : vertices) b.extend(v);
  return b;
}

double TriangleMesh::volume() const {
  // Relative to a point near the mesh, so that far-off meshes do not lose digits.
  Vec3 o = vertices.empty() ? Vec3::Zero() : vertices[0];
  double six = 0.0;
  for (const auto& t : triangles) {
    Vec3 a = vertices[size_t(t[0])] - o, b = vertices[size_t(t[1])] - o, c = vertices[size_t(t[2])] - o;
    six += a.dot(b.cross(c));
  }
  return six / 6.0;
}

int TriangleMesh::connectedPieces() const {
  std::vector<int> parent(triangles.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[size_t(x)] != x) x = parent[size_t(x)] = parent[size_t(parent[size_t(x)])];
    return x;
  };
  std::map<std::pair<int, int>, int> edgeOwner;
  for (size_t t = 0; t < triangles.size(); ++t)
    for (int e = 0; e < 3; ++e) {
      int a = triangles[t][size_t(e)], b = triangles[t][size_t((e + 1) % 3)];
      auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto [it, fresh] = edgeOwner.emplace(key, int(t));
      if (!fresh) parent[size_t(find(int(t)))] = find(it->second);
    }
  int n = 0;
  for (size_t t = 0; t < triangles.size(); ++t)
    if (find(int(t)) == int(t)) ++n;
  return n;
}

void TriangleMesh::append(const TriangleMesh& other) {
  int base = int(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles) triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

TriangleMesh meshOf(const ConvexHull& hull) {
  TriangleMesh m;
  m.vertices = hull.vertices;
  m.triangles = hull.triangles;
  return m;
}

// ---- Binary STL ------------------------------------------------------------------------------

namespace {

void putU32(std::string& s, uint32_t v) {
  for (int i = 0; i < 4; ++i) s.push_back(char((v >> (8 * i)) & 0xff));
}
void putU16(std::string& s, uint16_t v) {
  s.push_back(char(v & 0xff));
  s.push_back(char(v >> 8));
}
void putF32(std::string& s, double v) {
  float f = float(v);
  uint32_t u;
  std::memcpy(&u, &f, 4);
  putU32(s, u);
}
uint32_t getU32(const std::string& s, size_t at) {
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= uint32_t(uint8_t(s[at + size_t(i)])) << (8 * i);
  return v;
}
float getF32(const std::string& s, size_t at) {
  uint32_t u = getU32(s, at);
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

} // namespace

std::string binaryStl(const TriangleMesh& mesh, const std::string& header) {
  std::string s;
  s.reserve(84 + 50 * mesh.triangles.size());
  std::string h = header.substr(0, 80);
  // A binary STL whose header starts with "solid" confuses some readers into ASCII mode.
  if (h.compare(0, 5, "solid") == 0) h[0] = 'S';
  h.resize(80, ' ');
  s += h;
  putU32(s, uint32_t(mesh.triangles.size()));
  for (const auto& t : mesh.triangles) {
    // Rounded to float first, so that the normal is that of the triangle the file holds.
    Vec3 p[3];
    for (int k = 0; k < 3; ++k) p[k] = mesh.vertices[size_t(t[size_t(k)])].cast<float>().cast<double>();
    Vec3 n = (p[1] - p[0]).cross(p[2] - p[0]);
    double len = n.norm();
    n = len > 0 ? Vec3(n / len) : Vec3::Zero();
    for (int i = 0; i < 3; ++i) putF32(s, n[i]);
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 3; ++i) putF32(s, p[k][i]);
    putU16(s, 0);
  }
  return s;
}

Status writeBinaryStl(const std::string& path, const TriangleMesh& mesh, const std::string& header) {
  return writeFileAtomic(path, binaryStl(mesh, header));
}

Result<TriangleMesh> readBinaryStl(const std::string& path) {
  auto bytes = readFile(path);
  if (!bytes) return bytes.status();
  const std::string& s = *bytes;
  if (s.size() < 84) return Status::badInput("'" + path + "': too short for a binary STL");
  uint32_t n = getU32(s, 80);
  if (s.size() != 84 + size_t(n) * 50)
    return Status::badInput("'" + path + "': size does not match its " + std::to_string(n) +
                            " triangles (not binary STL?)");
  TriangleMesh m;
  std::map<std::tuple<float, float, float>, int> index;
  m.triangles.reserve(n);
  for (uint32_t t = 0; t < n; ++t) {
    size_t at = 84 + size_t(t) * 50 + 12;
    std::array<int, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      auto key = std::make_tuple(getF32(s, at), getF32(s, at + 4), getF32(s, at + 8));
      at += 12;
      auto [it, fresh] = index.emplace(key, int(m.vertices.size()));
      if (fresh) m.vertices.emplace_back(std::get<0>(key), std::get<1>(key), std::get<2>(key));
      tri[size_t(k)] = it->second;
    }
    m.triangles.push_back(tri);
  }
  return m;
}

// ---- 3MF -------------------------------------------------------------------------------------

namespace {

// A zip archive with stored (uncompressed) entries, as the OPC packaging of 3MF allows.
std::string zipStored(const std::vector<std::pair<std::string, std::string>>& entries) {
  std::string out, central;
  const uint16_t dosTime = 0, dosDate = (1 << 5) | 1; // 1980-01-01: reproducible output
  for (const auto& [name, data] : entries) {
    uint32_t crc = crc32(data), offset = uint32_t(out.size()), size = uint32_t(data.size());
    putU32(out, 0x04034b50);
    putU16(out, 20);
    putU16(out, 0);
    putU16(out, 0);
    putU16(out, dosTime);
    putU16(out, dosDate);
    putU32(out, crc);
    putU32(out, size);
    putU32(out, size);
    putU16(out, uint16_t(name.size()));
    putU16(out, 0);
    out += name;
    out += data;

    putU32(central, 0x02014b50);
    putU16(central, 20);
    putU16(central, 20);
    putU16(central, 0);
    putU16(central, 0);
    putU16(central, dosTime);
    putU16(central, dosDate);
    putU32(central, crc);
    putU32(central, size);
    putU32(central, size);
    putU16(central, uint16_t(name.size()));
    putU16(central, 0);
    putU16(central, 0);
    putU16(central, 0);
    putU16(central, 0);
    putU32(central, 0);
    putU32(central, offset);
    central += name;
  }
  uint32_t cdOffset = uint32_t(out.size());
  out += central;
  putU32(out, 0x06054b50);
  putU16(out, 0);
  putU16(out, 0);
  putU16(out, uint16_t(entries.size()));
  putU16(out, uint16_t(entries.size()));
  putU32(out, uint32_t(central.size()));
  putU32(out, cdOffset);
  putU16(out, 0);
  return out;
}

std::string xmlEscape(const std::string& s) {
  std::string r;
  for (char c : s) {
    if (c == '&')
      r += "&amp;";
    else if (c == '<')
      r += "&lt;";
    else if (c == '>')
      r += "&gt;";
    else if (c == '"')
      r += "&quot;";
    else
      r += c;
  }
  return r;
}

} // namespace

std::string threeMf(const std::vector<ThreeMfObject>& objects) {
  std::string model;
  model += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
           "<model unit=\"millimeter\" xml:lang=\"en-US\" "
           "xmlns=\"http://schemas.microsoft.com/3dmanufacturing/core/2015/02\">\n"
           " <metadata name=\"Application\">Mountwise</metadata>\n <resources>\n";
  for (size_t i = 0; i < objects.size(); ++i) {
    const auto& o = objects[i];
    model += "  <object id=\"" + std::to_string(i + 1) + "\" name=\"" + xmlEscape(o.name) +
             "\" type=\"model\">\n   <mesh>\n    <vertices>\n";
    for (const auto& v : o.mesh.vertices)
      model += "     <vertex x=\"" + formatNumber(v.x(), 9) + "\" y=\"" + formatNumber(v.y(), 9) + "\" z=\"" +
               formatNumber(v.z(), 9) + "\"/>\n";
    model += "    </vertices>\n    <triangles>\n";
    for (const auto& t : o.mesh.triangles)
      model += "     <triangle v1=\"" + std::to_string(t[0]) + "\" v2=\"" + std::to_string(t[1]) +
               "\" v3=\"" + std::to_string(t[2]) + "\"/>\n";
    model += "    </triangles>\n   </mesh>\n  </object>\n";
  }
  model += " </resources>\n <build>\n";
  for (size_t i = 0; i < objects.size(); ++i)
    model += "  <item objectid=\"" + std::to_string(i + 1) + "\"/>\n";
  model += " </build>\n</model>\n";

  std::string types = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                      "<Types xmlns=\"http://schemas.openxmlformats.org/package/2006/content-types\">\n"
                      " <Default Extension=\"rels\" "
                      "ContentType=\"application/vnd.openxmlformats-package.relationships+xml\"/>\n"
                      " <Default Extension=\"model\" "
                      "ContentType=\"application/vnd.ms-package.3dmanufacturing-3dmodel+xml\"/>\n"
                      "</Types>\n";
  std::string rels =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<Relationships xmlns=\"http://schemas.openxmlformats.org/package/2006/relationships\">\n"
      " <Relationship Target=\"/3D/3dmodel.model\" Id=\"rel0\" "
      "Type=\"http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel\"/>\n"
      "</Relationships>\n";
  return zipStored({{"[Content_Types].xml", types}, {"_rels/.rels", rels}, {"3D/3dmodel.model", model}});
}

} // namespace mw
