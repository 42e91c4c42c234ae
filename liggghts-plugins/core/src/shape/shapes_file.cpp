#include "idem/shape/shapes_file.h"

#include <fstream>
#include <iomanip>
#include <istream>
#include <ostream>

namespace idem::shape {

namespace {
constexpr const char* kMagic = "iDEM-shapes";
constexpr int kVersion = 1;
constexpr int kMinimumFaces = 4;  // a tetrahedron
}  // namespace

std::vector<Vec3> faceAreaVectors(const ConvexPolyhedron& polyhedron) {
  std::vector<Vec3> a;
  a.reserve(polyhedron.faceAreas().size());
  for (std::size_t f = 0; f < polyhedron.faceAreas().size(); ++f)
    a.push_back(polyhedron.faceNormals()[f] * polyhedron.faceAreas()[f]);
  return a;
}

void writeShapesFile(std::ostream& out, const std::vector<ShapeTemplateFaces>& templates) {
  out << kMagic << " " << kVersion << "\ntemplates " << templates.size() << "\n"
      << std::setprecision(17);
  for (std::size_t t = 0; t < templates.size(); ++t) {
    std::string name = templates[t].name;
    for (char& c : name)
      if (c == ' ' || c == '\t') c = '_';
    const auto& faces = templates[t].faceAreaVectors;
    out << "template " << t << " " << (name.empty() ? "unnamed" : name) << " " << faces.size()
        << "\n";
    for (const Vec3& a : faces) out << a.x() << " " << a.y() << " " << a.z() << "\n";
  }
}

std::vector<ShapeTemplateFaces> readShapesFile(std::istream& in, const std::string& source) {
  std::string magic, word;
  int version = 0;
  long count = -1;
  if (!(in >> magic >> version) || magic != kMagic || version != kVersion ||
      !(in >> word >> count) || word != "templates" || count < 0)
    throw ShapesFileError("cannot read an '" + std::string(kMagic) + " " +
                          std::to_string(kVersion) + "' file at " + source);
  std::vector<ShapeTemplateFaces> templates(static_cast<std::size_t>(count));
  for (long t = 0; t < count; ++t) {
    std::string key;
    long index = -1, faces = -1;
    if (!(in >> key >> index >> templates[t].name >> faces) || key != "template" || index != t ||
        faces < kMinimumFaces)
      throw ShapesFileError("malformed template " + std::to_string(t) + " in " + source);
    templates[t].faceAreaVectors.reserve(static_cast<std::size_t>(faces));
    for (long f = 0; f < faces; ++f) {
      double x, y, z;
      if (!(in >> x >> y >> z))
        throw ShapesFileError("truncated template " + std::to_string(t) + " in " + source);
      templates[t].faceAreaVectors.emplace_back(x, y, z);
    }
  }
  return templates;
}

std::vector<ShapeTemplateFaces> readShapesFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ShapesFileError("cannot open the shapes file " + path);
  return readShapesFile(in, path);
}

}  // namespace idem::shape
