#include "core/io/openmesh_reader.h"

#include "core/io/mesh_triangles.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <istream>
#include <mutex>
#include <sstream>
#include <streambuf>

namespace mw {
namespace {

Status bad(const std::string& msg) { return Status::badInput(msg); }

uint32_t le32(const unsigned char* p) {
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}
float leFloat(const unsigned char* p) {
  const uint32_t u = le32(p);
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

// Whitespace-separated words with the line each starts on.
class Words {
public:
  explicit Words(const std::string& s, size_t from = 0) : s_(s), i_(from) {}
  bool next(std::string& word, int& line) {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_])))
      if (s_[i_++] == '\n') ++line_;
    if (i_ >= s_.size()) return false;
    const size_t start = i_;
    while (i_ < s_.size() && !std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
    word.assign(s_, start, i_ - start);
    line = line_;
    return true;
  }
  void skipLine() {
    while (i_ < s_.size() && s_[i_] != '\n') ++i_;
  }

private:
  const std::string& s_;
  size_t i_ = 0;
  int line_ = 1;
};

bool parseDouble(const std::string& w, double& out) {
  if (w.empty()) return false;
  char* end = nullptr;
  out = std::strtod(w.c_str(), &end);
  return end == w.c_str() + w.size();
}

bool parseCount(const std::string& w, uint64_t& out) {
  if (w.empty() || !std::isdigit(static_cast<unsigned char>(w[0]))) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtoull(w.c_str(), &end, 10);
  return errno == 0 && end == w.c_str() + w.size();
}

// What the checks learnt about the file: what OpenMesh must read back.
struct Layout {
  bool binary = false, bigEndian = false;
  uint64_t vertices = 0; // declared (OFF, PLY) or counted (OBJ); 0 for STL (OpenMesh merges them)
  uint64_t faces = 0;    // declared (OFF, PLY) or counted (OBJ, STL)
};

// ---- STL ---------------------------------------------------------------------------------------

Result<Layout> checkBinaryStl(const std::string& b, uint32_t n) {
  const auto* data = reinterpret_cast<const unsigned char*>(b.data());
  for (uint32_t i = 0; i < n; ++i) {
    const unsigned char* tri = data + 84 + size_t(i) * 50 + 12; // after the facet normal
    for (int k = 0; k < 3; ++k) {
      const Vec3 v(leFloat(tri + 12 * k), leFloat(tri + 12 * k + 4), leFloat(tri + 12 * k + 8));
      if (!isFinite(v))
        return bad("binary STL triangle " + std::to_string(i) + " vertex " + std::to_string(k) +
                   " is not finite " + meshPointText(v));
    }
  }
  if (n == 0) return bad("no triangles found (the binary STL header says 0 triangles)");
  Layout l;
  l.binary = true;
  l.faces = n;
  return l;
}

// solid NAME / facet normal N / outer loop / vertex X Y Z (x3) / endloop / endfacet / ... / endsolid
Result<Layout> checkAsciiStl(const std::string& b) {
  Words words(b);
  std::string w;
  int line = 0, facetLine = 0;
  bool inFacet = false, ended = false;
  size_t facet = 0, vertex = 0; // facets closed, vertices read (both from 0)
  int nv = 0;
  auto at = [&](int l) { return "line " + std::to_string(l) + ": "; };
  while (words.next(w, line)) {
    for (char& c : w) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (w == "solid" || w == "endsolid") {
      if (inFacet)
        return bad(at(line) + "'" + w + "' inside facet " + std::to_string(facet) + " (missing 'endfacet')");
      ended = w == "endsolid";
      words.skipLine(); // the solid's name
    } else if (w == "facet") {
      if (inFacet)
        return bad(at(line) + "facet " + std::to_string(facet) + " is not closed (missing 'endfacet')");
      inFacet = true;
      facetLine = line;
      nv = 0;
    } else if (w == "vertex") {
      if (!inFacet) return bad(at(line) + "'vertex' outside a facet");
      Vec3 p;
      int got = 0;
      std::string c;
      int cl = line;
      bool more = true;
      while (got < 3 && (more = words.next(c, cl)) && parseDouble(c, p[got])) ++got;
      if (got < 3)
        return bad(
            at(line) + "vertex " + std::to_string(vertex) + " (facet " + std::to_string(facet) + ") has " +
            std::to_string(got) + " of 3 coordinates" +
            (more ? ", then '" + c.substr(0, 20) + "'" : std::string(" (the file ends there: truncated?)")));
      if (!isFinite(p))
        return bad(at(line) + "vertex " + std::to_string(vertex) + " (facet " + std::to_string(facet) +
                   ") is not finite " + meshPointText(p));
      if (nv == 3) return bad(at(line) + "facet " + std::to_string(facet) + " has more than 3 vertices");
      ++nv;
      ++vertex;
    } else if (w == "endfacet") {
      if (!inFacet) return bad(at(line) + "'endfacet' without 'facet'");
      if (nv != 3)
        return bad(at(line) + "facet " + std::to_string(facet) + " has " + std::to_string(nv) +
                   " vertices (expected 3)");
      inFacet = false;
      ++facet;
    }
    // "normal", "outer", "loop", "endloop" and the normal's numbers carry nothing we use.
  }
  if (inFacet)
    return bad("the file ends inside facet " + std::to_string(facet) + " (begun on line " +
               std::to_string(facetLine) + "): truncated?");
  if (facet == 0) return bad("no triangles found (not an STL or glTF mesh)");
  if (!ended)
    return bad("the ASCII STL ends after facet " + std::to_string(facet - 1) +
               " without 'endsolid' (truncated?)");
  Layout l;
  l.faces = facet;
  return l;
}

Result<Layout> checkStl(const std::string& b) {
  const uint64_t size = b.size();
  const uint32_t n = size >= 84 ? le32(reinterpret_cast<const unsigned char*>(b.data()) + 80) : 0;
  const uint64_t expected = 84 + 50 * uint64_t(n);
  // Binary first, by the size equation: binary files may also begin with "solid".
  if (size >= 84 && size == expected) return checkBinaryStl(b, n);
  // Text (an ASCII STL, or not a mesh at all) has no NUL byte; binary STL data nearly always does.
  if (std::memchr(b.data(), 0, b.size()) == nullptr) return checkAsciiStl(b);
  if (size >= 84)
    return bad("binary STL header says " + countText(n, "triangle") + " (" + std::to_string(expected) +
               " bytes) but the file has " + std::to_string(size) + " bytes (room for " +
               countText((size - 84) / 50, "triangle") + "): truncated or not an STL");
  return bad("no triangles found (" + std::to_string(size) +
             " bytes of binary data: not an STL or glTF mesh)");
}

// ---- OBJ ---------------------------------------------------------------------------------------

// Every "v" line has three finite coordinates and every "f" corner a vertex before it ("i",
// "i/t", "i//n", "i/t/n"; negative i counts back from the last vertex). Other lines (normals,
// texture coordinates, groups, materials, lines, points) carry nothing for the hull.
Result<Layout> checkObj(const std::string& b) {
  if (std::memchr(b.data(), 0, b.size()) != nullptr) return bad("binary data in an OBJ file (OBJ is text)");
  Layout l;
  int line = 0;
  size_t pos = 0;
  std::string text, word;
  while (pos < b.size()) {
    const size_t end = std::min(b.find('\n', pos), b.size());
    text.assign(b, pos, end - pos);
    pos = end + 1;
    ++line;
    const size_t hash = text.find('#');
    if (hash != std::string::npos) text.resize(hash);
    std::istringstream in(text);
    std::string key;
    if (!(in >> key)) continue;
    const std::string at = "line " + std::to_string(line) + ": ";
    if (key == "v") {
      Vec3 p;
      for (int k = 0; k < 3; ++k)
        if (!(in >> word) || !parseDouble(word, p[k]))
          return bad(at + "vertex " + std::to_string(l.vertices + 1) + " needs 3 numbers" +
                     (word.empty() || k == 0 ? std::string() : ", got '" + word.substr(0, 20) + "'"));
      if (!isFinite(p))
        return bad(at + "vertex " + std::to_string(l.vertices + 1) + " is not finite " + meshPointText(p));
      ++l.vertices;
    } else if (key == "f") {
      int corners = 0;
      while (in >> word) {
        const std::string index = word.substr(0, word.find('/'));
        char* stop = nullptr;
        errno = 0;
        const long long i = std::strtoll(index.c_str(), &stop, 10);
        if (index.empty() || *stop != 0 || errno != 0 || i == 0)
          return bad(at + "face corner '" + word.substr(0, 20) + "' is not a vertex index");
        const long long resolved = i > 0 ? i : (long long)(l.vertices) + 1 + i;
        if (resolved < 1 || resolved > (long long)(l.vertices))
          return bad(at + "face corner " + std::to_string(i) + " refers to a vertex that does not exist (" +
                     countText(l.vertices, "vertex") + " before this line)");
        ++corners;
      }
      if (corners < 3)
        return bad(at + "a face needs at least 3 corners, this one has " + std::to_string(corners));
      ++l.faces;
    }
  }
  if (l.faces == 0) return bad("no triangles found (the OBJ file has no 'f' lines)");
  return l;
}

// ---- OFF and PLY headers -----------------------------------------------------------------------

// Counts a header declares must fit in the file: a vertex takes at least `vertexBytes`, a face
// `faceBytes` (an OFF header claiming 10^9 vertices would otherwise make OpenMesh allocate them).
Status checkRoom(uint64_t vertices, uint64_t faces, uint64_t vertexBytes, uint64_t faceBytes, uint64_t size) {
  const long double need = (long double)(vertices)*vertexBytes + (long double)(faces)*faceBytes;
  if (need > (long double)(size))
    return bad("the header declares " + countText(vertices, "vertex") + " and " + countText(faces, "face") +
               ", more than " + std::to_string(size) + " bytes can hold (truncated, or a wrong header)");
  return Status::ok();
}

// Lines of a text body with their numbers; `comments` cuts each line at '#'.
class Lines {
public:
  Lines(const std::string& s, size_t from, int firstLine, bool comments)
      : s_(s), i_(from), line_(firstLine - 1), comments_(comments) {}
  // The next line with a word on it, split into words.
  bool next(std::vector<std::string>& words, int& line) {
    while (i_ < s_.size()) {
      const size_t end = std::min(s_.find('\n', i_), s_.size());
      std::string text = s_.substr(i_, end - i_);
      i_ = end + 1;
      ++line_;
      if (comments_ && text.find('#') != std::string::npos) text.resize(text.find('#'));
      std::istringstream in(text);
      words.clear();
      for (std::string w; in >> w;) words.push_back(w);
      if (words.empty()) continue;
      line = line_;
      return true;
    }
    return false;
  }

private:
  const std::string& s_;
  size_t i_;
  int line_;
  bool comments_;
};

std::string atLine(int line) { return "line " + std::to_string(line) + ": "; }

// Vertex `v` (from 0) on `line`: its first three words are finite coordinates.
Status checkCoordinates(const std::vector<std::string>& w, size_t first, uint64_t v, int line) {
  Vec3 p;
  for (int k = 0; k < 3; ++k)
    if (first + size_t(k) >= w.size() || !parseDouble(w[first + size_t(k)], p[k]))
      return bad(atLine(line) + "vertex " + std::to_string(v) + " needs 3 numbers" +
                 (first + size_t(k) < w.size() ? ", got '" + w[first + size_t(k)].substr(0, 20) + "'"
                                               : std::string()));
  if (!isFinite(p))
    return bad(atLine(line) + "vertex " + std::to_string(v) + " is not finite " + meshPointText(p));
  return Status::ok();
}

// Face `f` on `line`: words[first] is its corner count k >= 3, then k vertex indices below `vertices`.
// `used` receives how many words the face took.
Status checkFace(const std::vector<std::string>& w, size_t first, uint64_t f, uint64_t vertices, int line,
                 size_t& used) {
  uint64_t k = 0;
  if (first >= w.size() || !parseCount(w[first], k))
    return bad(atLine(line) + "face " + std::to_string(f) + " has no corner count");
  if (k < 3)
    return bad(atLine(line) + "face " + std::to_string(f) + " has " + std::to_string(k) +
               " corners (at least 3)");
  if (w.size() - first - 1 < k)
    return bad(atLine(line) + "face " + std::to_string(f) + " lists " + std::to_string(w.size() - first - 1) +
               " of its " + std::to_string(k) + " corners");
  for (uint64_t c = 0; c < k; ++c) {
    uint64_t i = 0;
    const std::string& word = w[first + 1 + size_t(c)];
    if (!parseCount(word, i) || i >= vertices)
      return bad(atLine(line) + "face " + std::to_string(f) + " corner '" + word.substr(0, 20) +
                 "' is not a vertex index (0 to " + std::to_string(vertices) + " - 1)");
  }
  used = size_t(k) + 1;
  return Status::ok();
}

// [ST][C][N]OFF, "nv nf ne", nv vertex lines, nf face lines (comments '#' anywhere). ASCII only.
// OpenMesh's OFF reader loops forever on a comment line, so it gets `clean`: the text without them.
Result<Layout> checkOff(const std::string& b, std::string& clean) {
  Lines lines(b, 0, 1, true);
  std::vector<std::string> w;
  int line = 0;
  if (!lines.next(w, line)) return bad("the OFF file has no header");
  std::string base = w[0];
  if (base.rfind("ST", 0) == 0) base.erase(0, 2);
  if (!base.empty() && base[0] == 'C') base.erase(0, 1);
  if (!base.empty() && base[0] == 'N') base.erase(0, 1);
  if (base == "4OFF" || base == "nOFF" || base == "4nOFF" || base == "n4OFF")
    return bad(atLine(line) + "'" + w[0] + "': only 3-D OFF files are read");
  if (base != "OFF")
    return bad(atLine(line) + "expected an OFF header ('OFF', 'COFF', 'NOFF', ...), got '" +
               w[0].substr(0, 20) + "'");
  if (w.size() > 1 && w[1] == "BINARY")
    return bad("binary OFF files are not read (save it as ASCII OFF, PLY or STL)");
  const std::string keyword = w[0];
  std::vector<std::string> counts(w.begin() + 1, w.end()); // counts may follow on the header line
  while (counts.size() < 3) {
    if (!lines.next(w, line)) return bad("the OFF header ends before its vertex, face and edge counts");
    counts.insert(counts.end(), w.begin(), w.end());
  }
  Layout l;
  uint64_t c[3] = {0, 0, 0};
  for (int k = 0; k < 3; ++k)
    if (!parseCount(counts[size_t(k)], c[k]))
      return bad(atLine(line) + "the OFF " +
                 (k == 0   ? "vertex"
                  : k == 1 ? "face"
                           : "edge") +
                 " count '" + counts[size_t(k)].substr(0, 20) + "' is not a non-negative integer");
  l.vertices = c[0];
  l.faces = c[1];
  if (l.faces == 0) return bad("no triangles found (the OFF header declares 0 faces)");
  Status room = checkRoom(l.vertices, l.faces, 6, 8, b.size()); // "0 0 0\n", "3 0 1 2\n"
  if (!room) return room;
  clean =
      keyword + "\n" + std::to_string(c[0]) + " " + std::to_string(c[1]) + " " + std::to_string(c[2]) + "\n";
  for (uint64_t v = 0; v < l.vertices; ++v) {
    if (!lines.next(w, line))
      return bad("the file ends after " + std::to_string(v) + " of its " + countText(l.vertices, "vertex") +
                 " (truncated?)");
    Status st = checkCoordinates(w, 0, v, line);
    if (!st) return st;
    for (const auto& x : w) clean += x + " ";
    clean += "\n";
  }
  for (uint64_t f = 0; f < l.faces; ++f) {
    if (!lines.next(w, line))
      return bad("the file ends after " + std::to_string(f) + " of its " + countText(l.faces, "face") +
                 " (truncated?)");
    size_t used = 0;
    Status st = checkFace(w, 0, f, l.vertices, line, used);
    if (!st) return st;
    for (const auto& x : w) clean += x + " ";
    clean += "\n";
  }
  return l;
}

int plyTypeSize(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

struct PlyProperty {
  std::string name;
  bool list = false;
  int size = 0, countSize = 0; // bytes of the value (of each item for a list), of a list's count
};
struct PlyElement {
  std::string name;
  uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

// ply / format ascii|binary_little_endian|binary_big_endian 1.0 / element vertex N (x, y, z) /
// element face M (a list vertex_indices) / ... / end_header, then the elements in order. An ASCII
// body is checked line by line (coordinates, corner indices); a binary one must have room for its
// counts, and what OpenMesh reads from it is checked afterwards.
Result<Layout> checkPly(const std::string& b) {
  if (b.compare(0, 3, "ply") != 0) return bad("line 1: expected 'ply'");
  size_t headerEnd = b.find("\nend_header");
  if (headerEnd == std::string::npos) return bad("the PLY header has no 'end_header' line (truncated?)");
  headerEnd = b.find('\n', headerEnd + 1);
  const size_t bodyStart = headerEnd == std::string::npos ? b.size() : headerEnd + 1;
  const std::string headerText = b.substr(0, bodyStart); // Lines keeps a reference
  Lines header(headerText, 0, 1, false);
  std::vector<std::string> w;
  int line = 0;
  Layout l;
  bool haveFormat = false;
  std::vector<PlyElement> elements;
  while (header.next(w, line)) {
    const std::string& key = w[0];
    const std::string at = atLine(line);
    if (key == "ply" || key == "comment" || key == "obj_info" || key == "end_header") continue;
    if (key == "format") {
      const std::string f = w.size() > 1 ? w[1] : "";
      if (f == "binary_little_endian" || f == "binary_big_endian") {
        l.binary = true;
        l.bigEndian = f == "binary_big_endian";
      } else if (f != "ascii") {
        return bad(at + "unknown PLY format '" + f.substr(0, 30) + "'");
      }
      haveFormat = true;
    } else if (key == "element") {
      PlyElement e;
      if (w.size() < 3 || !parseCount(w[2], e.count)) return bad(at + "an element needs a name and a count");
      e.name = w[1];
      elements.push_back(e);
    } else if (key == "property") {
      if (elements.empty()) return bad(at + "a property before any element");
      PlyProperty p;
      if (w.size() >= 5 && w[1] == "list") {
        p.list = true;
        p.countSize = plyTypeSize(w[2]);
        p.size = plyTypeSize(w[3]);
        p.name = w[4];
      } else if (w.size() >= 3) {
        p.size = plyTypeSize(w[1]);
        p.name = w[2];
      }
      if (!p.size || (p.list && !p.countSize))
        return bad(at + "unknown PLY property type in '" + key + " " + w[1] + "'");
      elements.back().properties.push_back(p);
    } else {
      return bad(at + "unknown PLY header line '" + key.substr(0, 20) + "'");
    }
  }
  if (!haveFormat) return bad("the PLY header has no 'format' line");
  const PlyElement* vertex = nullptr;
  const PlyElement* face = nullptr;
  for (const auto& e : elements) {
    if (e.name == "vertex") vertex = &e;
    if (e.name == "face") face = &e;
  }
  int xyz = 0;
  for (const auto& p : vertex ? vertex->properties : std::vector<PlyProperty>())
    xyz += !p.list && (p.name == "x" || p.name == "y" || p.name == "z");
  if (!vertex || xyz != 3) return bad("the PLY vertices need x, y and z properties");
  bool faceList = false;
  for (const auto& p : face ? face->properties : std::vector<PlyProperty>())
    faceList |= p.list && (p.name == "vertex_indices" || p.name == "vertex_index");
  if (!face || face->count == 0 || !faceList)
    return bad("no triangles found (the PLY file has no faces with vertex_indices)");
  l.vertices = vertex->count;
  l.faces = face->count;

  const uint64_t body = b.size() - bodyStart;
  if (l.binary) {
    uint64_t perVertex = 0, perFace = 0;
    for (const auto& p : vertex->properties) perVertex += uint64_t(p.list ? p.countSize : p.size);
    for (const auto& p : face->properties) perFace += uint64_t(p.list ? p.countSize + 3 * p.size : p.size);
    Status room = checkRoom(l.vertices, l.faces, perVertex, perFace, body);
    if (!room) return room;
    return l;
  }
  Status room = checkRoom(l.vertices, l.faces, 6, 8, body);
  if (!room) return room;
  Lines lines(b, bodyStart, line + 1, false);
  for (const auto& e : elements)
    for (uint64_t i = 0; i < e.count; ++i) {
      if (!lines.next(w, line))
        return bad("the file ends after " + std::to_string(i) + " of its " + std::to_string(e.count) + " " +
                   e.name + " elements (truncated?)");
      size_t at = 0;
      for (const auto& p : e.properties) {
        if (at >= w.size())
          return bad(atLine(line) + e.name + " " + std::to_string(i) + " has too few values");
        if (&e == face && p.list && (p.name == "vertex_indices" || p.name == "vertex_index")) {
          size_t used = 0;
          Status st = checkFace(w, at, i, l.vertices, line, used);
          if (!st) return st;
          at += used;
        } else if (p.list) {
          uint64_t k = 0;
          if (!parseCount(w[at], k))
            return bad(atLine(line) + "'" + w[at].substr(0, 20) + "' is not a list length");
          at += size_t(k) + 1;
        } else {
          double x = 0;
          if (!parseDouble(w[at], x))
            return bad(atLine(line) + e.name + " " + std::to_string(i) + ": '" + w[at].substr(0, 20) +
                       "' is not a number");
          if (&e == vertex && (p.name == "x" || p.name == "y" || p.name == "z") && !std::isfinite(x))
            return bad(atLine(line) + "vertex " + std::to_string(i) + " is not finite (" + p.name + " = " +
                       w[at] + ")");
          ++at;
        }
      }
    }
  return l;
}

// ---- OpenMesh ----------------------------------------------------------------------------------

struct DoubleTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
};
using ReadMesh = OpenMesh::PolyMesh_ArrayKernelT<DoubleTraits>;

// The bytes read in place (no copy of a large file): a read-only stream buffer that can seek.
class MemoryBuffer : public std::streambuf {
public:
  explicit MemoryBuffer(const std::string& s) {
    char* p = const_cast<char*>(s.data()); // never written: no overflow/putback of ours
    setg(p, p, p + s.size());
  }

protected:
  pos_type seekoff(off_type off, std::ios_base::seekdir dir, std::ios_base::openmode) override {
    char* target = (dir == std::ios_base::beg ? eback() : dir == std::ios_base::cur ? gptr() : egptr()) + off;
    if (target < eback() || target > egptr()) return pos_type(off_type(-1));
    setg(eback(), target, egptr());
    return pos_type(target - eback());
  }
  pos_type seekpos(pos_type pos, std::ios_base::openmode m) override {
    return seekoff(off_type(pos), std::ios_base::beg, m);
  }
};

// OpenMesh reports through its global omerr()/omlog() streams: they are silenced once, and each
// read collects omerr into a string (one read at a time: the streams are shared).
std::mutex& openMeshLock() {
  static std::mutex m;
  return m;
}

// Where omerr writes, connected once for the whole run: OpenMesh's disconnect() never deletes the
// target that connect() allocated, so connecting a stream per read leaked 16 bytes a read
// (LeakSanitizer in fuzz_replay_mesh_import; regression seed tests/core/io/meshes/box.obj).
// Call with openMeshLock() held.
std::ostringstream& openMeshErrors() {
  static std::ostringstream errors;
  static const bool connected = [] {
    omerr().disconnect(std::cerr);
    omlog().disable();
    omout().disable();
    return omerr().connect(errors);
  }();
  (void)connected;
  return errors;
}

size_t occurrences(const std::string& s, const char* what) {
  size_t n = 0;
  for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

std::string firstLine(const std::string& s) {
  std::string l = s.substr(0, s.find('\n'));
  while (!l.empty() && (l.back() == '\r' || l.back() == ' ' || l.back() == '.')) l.pop_back();
  return l;
}

} // namespace

const char* meshFileFormatName(MeshFileFormat f) {
  switch (f) {
  case MeshFileFormat::Stl:
    return "STL";
  case MeshFileFormat::Obj:
    return "OBJ";
  case MeshFileFormat::Off:
    return "OFF";
  case MeshFileFormat::Ply:
    return "PLY";
  }
  return "mesh";
}

Result<std::vector<Vec3>> readOpenMeshPoints(const std::string& bytes, MeshFileFormat format, double scale,
                                             std::vector<Vec3>* triangles) {
  std::string cleanOff; // OFF without its comments
  Result<Layout> layout = format == MeshFileFormat::Stl   ? checkStl(bytes)
                          : format == MeshFileFormat::Obj ? checkObj(bytes)
                          : format == MeshFileFormat::Off ? checkOff(bytes, cleanOff)
                                                          : checkPly(bytes);
  if (!layout) return layout.status();
  const Layout& l = layout.value();
  const std::string name = meshFileFormatName(format);

  ReadMesh mesh;
  mesh.request_vertex_status(); // marks the vertices OpenMesh duplicates for non-manifold faces
  mesh.request_face_status();
  OpenMesh::IO::Options o;
  if (l.binary) o += OpenMesh::IO::Options::Binary;
  if (l.binary && format == MeshFileFormat::Ply)
    o += l.bigEndian ? OpenMesh::IO::Options::MSB : OpenMesh::IO::Options::LSB;
  const std::string ext = format == MeshFileFormat::Stl   ? ".stl"
                          : format == MeshFileFormat::Obj ? ".obj"
                          : format == MeshFileFormat::Off ? ".off"
                                                          : ".ply";
  bool ok = false;
  std::string errors;
  {
    std::lock_guard<std::mutex> lock(openMeshLock());
    std::ostringstream& captured = openMeshErrors();
    captured.str("");
    captured.clear();
    MemoryBuffer buffer(format == MeshFileFormat::Off ? cleanOff : bytes);
    std::istream in(&buffer);
    try {
      ok = OpenMesh::IO::read_mesh(mesh, in, ext, o);
    } catch (const std::exception& e) {
      ok = false;
      captured << e.what() << "\n";
    }
    omerr().flush();
    errors = captured.str();
    captured.str("");
  }
  if (!ok)
    return bad("OpenMesh's " + name + " reader failed" +
               (errors.empty() ? std::string() : ": " + firstLine(errors)) +
               (occurrences(errors, "end of file") ? " (truncated?)" : ""));
  if (occurrences(errors, "invalid vertex index"))
    return bad(countText(occurrences(errors, "invalid vertex index"), "face") +
               " refer to vertices that do not exist (indices count from 0)");

  size_t duplicated = 0; // vertices OpenMesh added to keep the mesh manifold
  for (const auto v : mesh.vertices()) duplicated += mesh.status(v).fixed_nonmanifold() ? 1 : 0;
  const uint64_t vertices = mesh.n_vertices() - duplicated;
  if (l.vertices > 0 && vertices != l.vertices)
    return bad("OpenMesh read " + std::to_string(vertices) + " of the " + countText(l.vertices, "vertex") +
               (format == MeshFileFormat::Obj ? " of the file" : " its header declares") +
               " (a number it could not read, or the file is truncated)");
  // Faces it dropped because two corners are one vertex are degenerate, and counted as such.
  const uint64_t refused = format == MeshFileFormat::Stl ? 0 : occurrences(errors, "equal vertices");
  const uint64_t faces = mesh.n_faces() + refused;
  if (format != MeshFileFormat::Stl && faces != l.faces)
    return bad("OpenMesh read " + std::to_string(faces) + " of the " + countText(l.faces, "face") +
               (format == MeshFileFormat::Obj ? " of the file" : " its header declares") + " (truncated?)");

  MeshTriangles t;
  t.corners = triangles;
  size_t index = 0;
  std::vector<Vec3> corners;
  for (const auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      return bad("vertex " + std::to_string(index) + " is not finite " +
                 meshPointText(Vec3(p[0], p[1], p[2])));
    ++index;
  }
  for (const auto f : mesh.faces()) {
    corners.clear();
    for (const auto v : mesh.fv_range(f)) {
      const auto& p = mesh.point(v);
      corners.push_back(scale * Vec3(p[0], p[1], p[2]));
    }
    for (size_t k = 1; k + 1 < corners.size(); ++k) t.add(corners[0], corners[k], corners[k + 1]); // a fan
  }
  // OpenMesh drops STL triangles two of whose corners are one point; none read of a file our checks
  // passed means it did not understand the file (a dialect), not that every triangle is degenerate.
  if (format == MeshFileFormat::Stl && mesh.n_faces() == 0 && mesh.n_vertices() == 0)
    return bad("OpenMesh's STL reader read no triangle of the " + countText(l.faces, "triangle") +
               " in the file");
  // STL triangles OpenMesh dropped (corners that are one point) and faces it refused: zero area.
  const uint64_t dropped =
      format == MeshFileFormat::Stl ? l.faces - std::min<uint64_t>(l.faces, mesh.n_faces()) : refused;
  t.total += dropped;
  t.degenerate += dropped;
  return t.finish("the " + name + " file has no faces");
}

} // namespace mw
