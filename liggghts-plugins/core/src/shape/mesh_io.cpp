#include "idem/shape/mesh_io.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <stdexcept>

namespace idem::shape {

namespace {

std::ifstream openOrThrow(const std::string& path, std::ios::openmode mode = std::ios::in) {
  std::ifstream in(path, mode);
  if (!in) throw std::runtime_error(path + ": cannot open file for reading");
  return in;
}

[[noreturn]] void fail(const std::string& path, int line, const std::string& what) {
  throw std::invalid_argument(path + ":" + std::to_string(line) + ": " + what);
}

// Strict number parsing: the whole token must be a finite-or-not double ("1e3", "nan").
bool parseDouble(const std::string& token, double& value) {
  std::istringstream is(token);
  is >> value;
  return !is.fail() && is.peek() == std::char_traits<char>::eof();
}

bool parseInt(const std::string& token, long& value) {
  std::istringstream is(token);
  is >> value;
  return !is.fail() && is.peek() == std::char_traits<char>::eof();
}

std::vector<std::string> tokens(const std::string& line) {
  std::istringstream is(line.substr(0, line.find('#')));
  return {std::istream_iterator<std::string>(is), std::istream_iterator<std::string>()};
}

Vec3 parseVec3(const std::string& path, int line, const std::vector<std::string>& t,
               std::size_t first, const char* what) {
  Vec3 v;
  for (int k = 0; k < 3; ++k) {
    if (first + k >= t.size())
      fail(path, line,
           std::string(what) + ": expected 3 coordinates, got " +
               std::to_string(t.size() - std::min(first, t.size())));
    if (!parseDouble(t[first + k], v[k]))
      fail(path, line, std::string(what) + ": '" + t[first + k] + "' is not a number");
  }
  return v;
}

std::string lowerExtension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

FaceList readOff(const std::string& path) {
  std::ifstream in = openOrThrow(path);
  FaceList mesh;
  std::string text;
  int lineNo = 0;
  long nv = -1, nf = -1;
  bool keywordAllowed = true;
  while (std::getline(in, text)) {
    ++lineNo;
    std::vector<std::string> t = tokens(text);
    if (t.empty()) continue;
    if (keywordAllowed && t[0] == "OFF") {
      t.erase(t.begin());
      keywordAllowed = false;
      if (t.empty()) continue;
    }
    keywordAllowed = false;
    if (nv < 0) {
      long ne = 0;
      if (t.size() < 2 || !parseInt(t[0], nv) || !parseInt(t[1], nf) ||
          (t.size() > 2 && !parseInt(t[2], ne)) || nv < 0 || nf < 0)
        fail(path, lineNo, "expected the counts 'nVertices nFaces nEdges', got '" + text + "'");
    } else if (static_cast<long>(mesh.vertices.size()) < nv) {
      mesh.vertices.push_back(parseVec3(path, lineNo, t, 0, "vertex"));
    } else if (static_cast<long>(mesh.faces.size()) < nf) {
      long k = 0;
      if (!parseInt(t[0], k) || k < 3)
        fail(path, lineNo, "face: expected a vertex count >= 3 first, got '" + t[0] + "'");
      if (static_cast<long>(t.size()) < 1 + k)
        fail(path, lineNo,
             "face: announces " + std::to_string(k) + " vertices but lists " +
                 std::to_string(t.size() - 1));
      Face f;
      for (long i = 1; i <= k; ++i) {
        long idx = 0;
        if (!parseInt(t[i], idx) || idx < 0 || idx >= nv)
          fail(path, lineNo,
               "face: vertex index '" + t[i] + "' is not in 0.." + std::to_string(nv - 1));
        f.push_back(static_cast<int>(idx));
      }
      mesh.faces.push_back(std::move(f));
    } else {
      fail(path, lineNo, "unexpected content after the last face: '" + text + "'");
    }
  }
  if (nv < 0) fail(path, lineNo, "no 'nVertices nFaces nEdges' line: not an OFF file");
  if (static_cast<long>(mesh.vertices.size()) < nv || static_cast<long>(mesh.faces.size()) < nf)
    fail(path, lineNo,
         "file ends early: read " + std::to_string(mesh.vertices.size()) + " of " +
             std::to_string(nv) + " vertices and " + std::to_string(mesh.faces.size()) + " of " +
             std::to_string(nf) + " faces");
  return mesh;
}

FaceList readObj(const std::string& path) {
  std::ifstream in = openOrThrow(path);
  FaceList mesh;
  std::string text;
  int lineNo = 0;
  std::vector<int> faceLines;
  while (std::getline(in, text)) {
    ++lineNo;
    const std::vector<std::string> t = tokens(text);
    if (t.empty()) continue;
    if (t[0] == "v") {
      mesh.vertices.push_back(parseVec3(path, lineNo, t, 1, "vertex"));
    } else if (t[0] == "f") {
      if (t.size() < 4)
        fail(path, lineNo,
             "face: needs at least 3 vertex indices, got " + std::to_string(t.size() - 1));
      Face f;
      for (std::size_t i = 1; i < t.size(); ++i) {
        long idx = 0;
        const std::string first = t[i].substr(0, t[i].find('/'));  // "v/vt/vn" -> "v"
        const long n = static_cast<long>(mesh.vertices.size());
        if (!parseInt(first, idx) || idx == 0)
          fail(path, lineNo, "face: '" + t[i] + "' is not a vertex index (1-based or negative)");
        const long zeroBased = idx > 0 ? idx - 1 : n + idx;  // negative: relative to the end
        if (zeroBased < 0 || zeroBased >= n)
          fail(path, lineNo,
               "face: vertex index " + first + " refers to no vertex (" + std::to_string(n) +
                   " defined so far)");
        f.push_back(static_cast<int>(zeroBased));
      }
      mesh.faces.push_back(std::move(f));
    }
  }
  if (mesh.vertices.empty() || mesh.faces.empty())
    fail(path, lineNo, "no 'v' or no 'f' lines: not a polyhedron OBJ file");
  return mesh;
}

FaceList readStl(const std::string& path) {
  std::ifstream in = openOrThrow(path, std::ios::in | std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  FaceList mesh;
  std::map<std::array<double, 3>, int> weld;  // exact coordinates -> vertex index
  auto vertexIndex = [&](const Vec3& v) {
    const auto [it, inserted] =
        weld.emplace(std::array<double, 3>{v.x(), v.y(), v.z()}, mesh.vertices.size());
    if (inserted) mesh.vertices.push_back(v);
    return it->second;
  };

  std::uint32_t count = 0;
  if (bytes.size() >= 84) std::memcpy(&count, bytes.data() + 80, 4);  // little-endian host
  static_assert(sizeof(float) == 4, "binary STL stores IEEE float32");
  if (bytes.size() >= 84 && bytes.size() == 84 + 50ull * count) {
    for (std::uint32_t t = 0; t < count; ++t) {
      const char* rec = bytes.data() + 84 + 50ull * t;
      Face f;
      for (int k = 0; k < 3; ++k) {
        float xyz[3];
        std::memcpy(xyz, rec + 12 + 12 * k, 12);  // skip the stored normal
        f.push_back(vertexIndex(Vec3(xyz[0], xyz[1], xyz[2])));
      }
      mesh.faces.push_back(std::move(f));
    }
    return mesh;
  }

  // ASCII STL starts with "solid" and is text; a binary file whose size does not match its
  // triangle count (truncated, or padded) is reported as such, even if its header says solid.
  if (bytes.compare(0, 5, "solid") != 0 || bytes.find('\0') != std::string::npos)
    fail(path, 1,
         "neither binary STL (the header announces " + std::to_string(count) +
             " triangles = " + std::to_string(84 + 50ull * count) + " bytes, the file has " +
             std::to_string(bytes.size()) + ") nor ASCII STL (text starting with 'solid')");
  std::istringstream text(bytes);
  std::string line;
  int lineNo = 0;
  bool inFacet = false, sawSolid = false;
  Face f;
  int facetLine = 0;
  while (std::getline(text, line)) {
    ++lineNo;
    const std::vector<std::string> t = tokens(line);
    if (t.empty()) continue;
    if (!sawSolid) {
      sawSolid = true;  // the "solid name" line, checked above
    } else if (t[0] == "facet") {
      if (inFacet) fail(path, lineNo, "'facet' inside a facet (missing 'endfacet')");
      inFacet = true;
      facetLine = lineNo;
      f.clear();
    } else if (t[0] == "vertex") {
      if (!inFacet) fail(path, lineNo, "'vertex' outside a facet");
      f.push_back(vertexIndex(parseVec3(path, lineNo, t, 1, "vertex")));
    } else if (t[0] == "endfacet") {
      if (!inFacet) fail(path, lineNo, "'endfacet' without 'facet'");
      if (f.size() != 3)
        fail(path, facetLine,
             "facet has " + std::to_string(f.size()) + " vertices; STL facets are triangles (3)");
      mesh.faces.push_back(f);
      inFacet = false;
    } else if (t[0] == "endsolid") {
      break;
    } else if (t[0] != "outer" && t[0] != "endloop") {
      fail(path, lineNo, "unknown keyword '" + t[0] + "' in ASCII STL");
    }
  }
  if (inFacet) fail(path, lineNo, "file ends inside a facet");
  if (mesh.faces.empty()) fail(path, lineNo, "no facets");
  return mesh;
}

ConvexPolyhedron readPolyhedron(const std::string& path, const Tolerances& tolerances) {
  const std::string ext = lowerExtension(path);
  FaceList mesh;
  Tolerances tol = tolerances;
  if (ext == "off") {
    mesh = readOff(path);
  } else if (ext == "obj") {
    mesh = readObj(path);
  } else if (ext == "stl") {
    mesh = readStl(path);
    tol.relative = std::max(tol.relative, 1e-6);  // float32 coordinates
  } else {
    throw std::invalid_argument(path + ": unknown shape file extension '." + ext +
                                "'; accepted: .off, .obj, .stl");
  }
  try {
    return ConvexPolyhedron::fromFaces(mesh.vertices, mesh.faces, tol);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
}

}  // namespace idem::shape
