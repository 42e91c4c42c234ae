// Generators: the paper's random spheroid polyhedra, boxes, Platonic solids.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "idem/shape/generators.h"

namespace idem::shape {
namespace {

TEST(ShapeGenerators, SpheroidPointsLieOnTheSpheroidAndAreReproducible) {
  const std::vector<Vec3> p = spheroidSurfacePoints(500, 1.5, 0.5, 42);
  ASSERT_EQ(p.size(), 500u);
  for (const Vec3& x : p)
    EXPECT_NEAR((x.x() * x.x() + x.y() * x.y()) / 2.25 + x.z() * x.z() / 0.25, 1.0, 1e-14);
  EXPECT_EQ(p, spheroidSurfacePoints(500, 1.5, 0.5, 42));
  EXPECT_NE(p, spheroidSurfacePoints(500, 1.5, 0.5, 43));
}

TEST(ShapeGenerators, SpheroidPointsAreUniformBySurfaceArea) {
  // Fraction of the prolate spheroid's area with |z| < c/2, by Simpson integration of
  // dA/dz = 2 pi a sqrt(1 - z^2 (c^2 - a^2) / c^4) (surface of revolution), against the
  // sampled fraction. "Sphere then scale" would give exactly 1/2 (Archimedes).
  const double a = 1.0, c = 3.0;
  auto dAdz = [&](double z) { return std::sqrt(1.0 - z * z * (c * c - a * a) / (c * c * c * c)); };
  auto simpson = [&](double lo, double hi) {
    const int n = 2000;
    const double h = (hi - lo) / n;
    double s = dAdz(lo) + dAdz(hi);
    for (int i = 1; i < n; ++i) s += (i % 2 ? 4 : 2) * dAdz(lo + i * h);
    return s * h / 3.0;
  };
  const double expected = simpson(0.0, c / 2) / simpson(0.0, c);
  const int n = 200000;
  const std::vector<Vec3> p = spheroidSurfacePoints(n, a, c, 1);
  int inside = 0;
  for (const Vec3& x : p) inside += std::abs(x.z()) < c / 2;
  const double sigma = std::sqrt(expected * (1 - expected) / n);
  EXPECT_NEAR(static_cast<double>(inside) / n, expected, 4.0 * sigma);
  EXPECT_GT(expected - 0.5, 20.0 * sigma);  // the test can tell the two samplings apart
}

TEST(ShapeGenerators, PaperPolyhedronHasAllCornersAsVertices) {
  for (double ar : {0.5, 0.75, 1.0, 1.5, 2.0}) {  // Table 2
    const ConvexPolyhedron p = randomSpheroidPolyhedron(25, ar, 7);
    // Every point of a strictly convex surface is extreme, so all 25 are corners.
    EXPECT_EQ(p.vertices().size(), 25u) << "AR=" << ar;
    const int V = 25, F = static_cast<int>(p.faces().size());
    EXPECT_EQ(V - static_cast<int>(p.edges().size()) + F, 2);
    for (const Face& f : p.faces()) EXPECT_EQ(f.size(), 3u);  // random: no coplanar quads
    EXPECT_EQ(F, 2 * V - 4);                                  // triangulated sphere
    EXPECT_EQ(p.vertices(), randomSpheroidPolyhedron(25, ar, 7).vertices());
  }
}

TEST(ShapeGenerators, SameShapeWhateverWasBuiltBefore) {
  // A template must depend on its seed only, bit for bit (every MPI rank builds its own copy,
  // after a different history of other shapes): CGAL's face order once depended on the heap.
  const ConvexPolyhedron first = randomSpheroidPolyhedron(25, 1.5, 11);
  std::vector<std::unique_ptr<ConvexPolyhedron>> others;
  for (int k = 0; k < 40; ++k) {
    others.push_back(std::make_unique<ConvexPolyhedron>(randomSpheroidPolyhedron(8 + k, 0.5 + 0.05 * k, 100 + k)));
    if (k % 3 == 0) others.erase(others.begin());  // free some of them again
  }
  const ConvexPolyhedron again = randomSpheroidPolyhedron(25, 1.5, 11);
  EXPECT_EQ(first.vertices(), again.vertices());
  ASSERT_EQ(first.faces().size(), again.faces().size());
  for (std::size_t f = 0; f < first.faces().size(); ++f) EXPECT_EQ(first.faces()[f], again.faces()[f]);
  EXPECT_EQ(first.volume(), again.volume());
}

TEST(ShapeGenerators, AspectRatioShowsInTheBodyExtents) {
  // Many corners: the hull approaches the spheroid, whose body-frame extents are 2c along
  // the symmetry axis and 2a across it. Prolate: symmetry axis = smallest moment = body x.
  // Oblate: symmetry axis = largest moment = body z.
  for (double ar : {0.5, 2.0}) {
    const ConvexPolyhedron p = randomSpheroidPolyhedron(3000, ar, 3);
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
    for (const Vec3& v : p.vertices()) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    const Vec3 extent = hi - lo;
    const int axis = ar > 1 ? 0 : 2;
    const int other = ar > 1 ? 2 : 0;
    EXPECT_NEAR(extent[axis] / extent[other], ar, 0.02 * ar) << extent.transpose();
    // volume -> 4/3 pi a^2 c from below
    const double V = 4.0 / 3.0 * M_PI * ar;
    EXPECT_LT(p.volume(), V);
    EXPECT_GT(p.volume(), 0.98 * V);
  }
}

TEST(ShapeGenerators, BoxHasAnalyticVolumeAndInertia) {
  const ConvexPolyhedron b = box(1.0, 2.0, 3.0);
  EXPECT_NEAR(b.volume(), 6.0, 1e-14);
  EXPECT_NEAR(b.surfaceArea(), 2 * (2.0 + 3.0 + 6.0), 1e-13);
  // I = m (b^2 + c^2)/12 etc., ascending: about the long edge first
  EXPECT_NEAR(b.principalMoments()[0], 6.0 * (1 + 4) / 12.0, 1e-13);
  EXPECT_NEAR(b.principalMoments()[1], 6.0 * (1 + 9) / 12.0, 1e-13);
  EXPECT_NEAR(b.principalMoments()[2], 6.0 * (4 + 9) / 12.0, 1e-13);
  EXPECT_EQ(b.faces().size(), 6u);
  EXPECT_THROW(box(1.0, 0.0, 1.0), std::invalid_argument);
}

struct SolidCase {
  RegularSolid kind;
  const char* name;
  std::size_t vertices, faces, faceSize;
  double volume;   // per edge^3
  double surface;  // per edge^2
};

TEST(ShapeGenerators, PlatonicSolidsMatchTextbookFormulas) {
  const double s5 = std::sqrt(5.0), s3 = std::sqrt(3.0), s2 = std::sqrt(2.0);
  const SolidCase cases[] = {
      {RegularSolid::Tetrahedron, "tetrahedron", 4, 4, 3, 1.0 / (6 * s2), s3},
      {RegularSolid::Cube, "cube", 8, 6, 4, 1.0, 6.0},
      {RegularSolid::Octahedron, "octahedron", 6, 8, 3, s2 / 3, 2 * s3},
      {RegularSolid::Dodecahedron, "dodecahedron", 20, 12, 5, (15 + 7 * s5) / 4,
       3 * std::sqrt(25 + 10 * s5)},
      {RegularSolid::Icosahedron, "icosahedron", 12, 20, 3, 5 * (3 + s5) / 12, 5 * s3},
  };
  const double e = 0.8;
  for (const SolidCase& c : cases) {
    const ConvexPolyhedron p = regularSolid(regularSolidFromName(c.name), e);
    EXPECT_EQ(p.vertices().size(), c.vertices) << c.name;
    EXPECT_EQ(p.faces().size(), c.faces) << c.name;
    EXPECT_EQ(p.edges().size(), c.vertices + c.faces - 2) << c.name;  // Euler
    for (const Face& f : p.faces()) EXPECT_EQ(f.size(), c.faceSize) << c.name;
    for (const Edge& ed : p.edges())
      EXPECT_NEAR((p.vertices()[ed[0]] - p.vertices()[ed[1]]).norm(), e, 1e-14) << c.name;
    EXPECT_NEAR(p.volume(), c.volume * e * e * e, 1e-13) << c.name;
    EXPECT_NEAR(p.surfaceArea(), c.surface * e * e, 1e-13) << c.name;
    // Platonic solids are inertially isotropic.
    EXPECT_NEAR(p.principalMoments()[2] - p.principalMoments()[0], 0.0, 1e-14) << c.name;
  }
  try {
    regularSolidFromName("sphere");
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& ex) {
    EXPECT_NE(std::string(ex.what()).find("accepted: tetrahedron, cube"), std::string::npos);
  }
}

}  // namespace
}  // namespace idem::shape
