// Support mapping and supporting face against brute force and analytic boxes.
#include <gtest/gtest.h>

#include <random>

#include "idem/shape/convex_polyhedron.h"
#include "idem/shape/generators.h"

namespace idem::shape {
namespace {

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

Vec3 randomDirection(std::mt19937_64& rng) {
  return Vec3(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
}

TEST(ShapeSupport, HillClimbingSupportEqualsBruteForceMaximum) {
  std::mt19937_64 rng(31);
  for (int shape = 0; shape < 10; ++shape) {
    const ConvexPolyhedron p = randomSpheroidPolyhedron(25 + 40 * shape, 0.5 + 0.2 * shape, shape);
    const int n = static_cast<int>(p.vertices().size());
    for (int trial = 0; trial < 200; ++trial) {
      const Vec3 d = randomDirection(rng);
      double brute = -1e300;
      for (const Vec3& v : p.vertices()) brute = std::max(brute, d.dot(v));
      const int hint = static_cast<int>(rng() % n);
      EXPECT_DOUBLE_EQ(d.dot(p.vertices()[p.supportIndex(d, hint)]), brute);
      EXPECT_DOUBLE_EQ(d.dot(p.support(d)), brute);
    }
  }
}

TEST(ShapeSupport, BoxSupportIsTheCornerOfTheSignOctant) {
  const ConvexPolyhedron b = box(1.0, 2.0, 3.0);  // body axes: x <- c, y <- b, z <- a (signed)
  std::mt19937_64 rng(32);
  for (int trial = 0; trial < 100; ++trial) {
    const Vec3 d = randomDirection(rng);
    const Vec3 s = b.support(d);
    // support of a centred box with half extents h: (sign(d_i) h_i)
    for (int i = 0; i < 3; ++i) {
      double h = 0.0;
      for (const Vec3& v : b.vertices()) h = std::max(h, std::abs(v[i]));
      EXPECT_DOUBLE_EQ(s[i], d[i] > 0 ? h : -h);
    }
  }
}

TEST(ShapeSupport, SupportingFaceIsTheFaceWhoseNormalIsNearest) {
  std::mt19937_64 rng(33);
  const ConvexPolyhedron p = randomSpheroidPolyhedron(40, 1.3, 5);
  for (std::size_t f = 0; f < p.faces().size(); ++f) {
    // Perturb the normal by less than half the smallest angle to any other normal.
    double minAngle = M_PI;
    for (std::size_t g = 0; g < p.faces().size(); ++g)
      if (g != f)
        minAngle = std::min(minAngle,
                            std::acos(std::min(1.0, p.faceNormals()[f].dot(p.faceNormals()[g]))));
    const Vec3 d = p.faceNormals()[f] + 0.4 * minAngle * randomDirection(rng).normalized();
    EXPECT_EQ(p.supportingFaceIndex(d), static_cast<int>(f));
    const std::vector<Vec3> verts = p.supportingFace(d);
    ASSERT_EQ(verts.size(), p.faces()[f].size());
    // returned counter-clockwise: the loop's right-hand normal is the outward normal
    EXPECT_GT((verts[1] - verts[0]).cross(verts[2] - verts[0]).dot(p.faceNormals()[f]), 0.0);
  }
  // Cube: a direction within 45 degrees of +x selects the face whose corners have x = +a/2.
  const ConvexPolyhedron cube = regularSolid(RegularSolid::Cube, 2.0);
  for (const Vec3& v : cube.supportingFace(Vec3(1.0, 0.3, -0.6))) EXPECT_DOUBLE_EQ(v.x(), 1.0);
}

}  // namespace
}  // namespace idem::shape
