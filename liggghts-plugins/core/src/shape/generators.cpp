#include "idem/shape/generators.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace idem::shape {

namespace {

// Uniform double in [0, 1) from the top 53 bits: identical on every platform, unlike
// std::uniform_real_distribution.
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

Vec3 uniformUnitVector(std::mt19937_64& rng) {
  for (;;) {
    const Vec3 p(2.0 * uniform01(rng) - 1.0, 2.0 * uniform01(rng) - 1.0,
                 2.0 * uniform01(rng) - 1.0);
    const double r2 = p.squaredNorm();
    if (r2 <= 1.0 && r2 > 1e-6) return p / std::sqrt(r2);
  }
}

void requirePositive(double value, const char* what, const char* where) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw std::invalid_argument(std::string(where) + ": " + what + " must be finite and > 0, got " +
                                std::to_string(value));
}

}  // namespace

std::vector<Vec3> spheroidSurfacePoints(int count, double a, double c, std::uint64_t seed) {
  requirePositive(a, "semi-axis a", "spheroidSurfacePoints");
  requirePositive(c, "semi-axis c", "spheroidSurfacePoints");
  if (count < 0) throw std::invalid_argument("spheroidSurfacePoints: count must be >= 0");
  std::mt19937_64 rng(seed);
  const double minAxis = std::min(a, c);
  std::vector<Vec3> points;
  points.reserve(count);
  while (static_cast<int>(points.size()) < count) {
    const Vec3 n = uniformUnitVector(rng);
    // Area stretch of n -> A n is det(A) |A^-1 n|; divided by its maximum det(A)/min(a,c).
    const double keep =
        minAxis * std::sqrt((n.x() * n.x() + n.y() * n.y()) / (a * a) + n.z() * n.z() / (c * c));
    if (uniform01(rng) < keep) points.emplace_back(a * n.x(), a * n.y(), c * n.z());
  }
  return points;
}

ConvexPolyhedron randomSpheroidPolyhedron(int corners, double aspectRatio, std::uint64_t seed) {
  if (corners < 4)
    throw std::invalid_argument("randomSpheroidPolyhedron: corners must be >= 4, got " +
                                std::to_string(corners));
  requirePositive(aspectRatio, "aspectRatio", "randomSpheroidPolyhedron");
  return ConvexPolyhedron::fromPoints(spheroidSurfacePoints(corners, 1.0, aspectRatio, seed));
}

ConvexPolyhedron box(double a, double b, double c) {
  requirePositive(a, "edge a", "box");
  requirePositive(b, "edge b", "box");
  requirePositive(c, "edge c", "box");
  std::vector<Vec3> p;
  for (int i = 0; i < 8; ++i)
    p.emplace_back((i & 1 ? 0.5 : -0.5) * a, (i & 2 ? 0.5 : -0.5) * b, (i & 4 ? 0.5 : -0.5) * c);
  return ConvexPolyhedron::fromPoints(p);
}

ConvexPolyhedron regularSolid(RegularSolid kind, double edgeLength) {
  requirePositive(edgeLength, "edgeLength", "regularSolid");
  const double phi = 0.5 * (1.0 + std::sqrt(5.0));  // golden ratio
  std::vector<Vec3> p;
  double edge = 0.0;  // edge length of the point set below
  switch (kind) {
    case RegularSolid::Tetrahedron:  // alternate cube corners
      p = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
      edge = 2.0 * std::sqrt(2.0);
      break;
    case RegularSolid::Cube:
      for (int i = 0; i < 8; ++i) p.emplace_back(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
      edge = 2.0;
      break;
    case RegularSolid::Octahedron:
      p = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
      edge = std::sqrt(2.0);
      break;
    case RegularSolid::Dodecahedron:  // cube corners + 3 golden rectangles
      for (int i = 0; i < 8; ++i) p.emplace_back(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
      for (int s = 0; s < 4; ++s) {
        const double u = (s & 1 ? 1.0 : -1.0) / phi, v = (s & 2 ? 1.0 : -1.0) * phi;
        p.emplace_back(0.0, u, v);
        p.emplace_back(u, v, 0.0);
        p.emplace_back(v, 0.0, u);
      }
      edge = 2.0 / phi;
      break;
    case RegularSolid::Icosahedron:  // 3 golden rectangles
      for (int s = 0; s < 4; ++s) {
        const double u = s & 1 ? 1.0 : -1.0, v = (s & 2 ? 1.0 : -1.0) * phi;
        p.emplace_back(0.0, u, v);
        p.emplace_back(u, v, 0.0);
        p.emplace_back(v, 0.0, u);
      }
      edge = 2.0;
      break;
  }
  for (Vec3& v : p) v *= edgeLength / edge;
  return ConvexPolyhedron::fromPoints(p);
}

RegularSolid regularSolidFromName(const std::string& name) {
  if (name == "tetrahedron") return RegularSolid::Tetrahedron;
  if (name == "cube") return RegularSolid::Cube;
  if (name == "octahedron") return RegularSolid::Octahedron;
  if (name == "dodecahedron") return RegularSolid::Dodecahedron;
  if (name == "icosahedron") return RegularSolid::Icosahedron;
  throw std::invalid_argument("regular solid '" + name +
                              "' is unknown; accepted: tetrahedron, cube, octahedron, "
                              "dodecahedron, icosahedron");
}

}  // namespace idem::shape
