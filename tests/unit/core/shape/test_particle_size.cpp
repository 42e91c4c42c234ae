// Particle size: the paper's Fig. 3 procedure and the square-sieve size, against analytic
// values, certificates and brute force.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "idem/shape/generators.h"
#include "idem/shape/particle_size.h"
#include "idem/shape/polygon2d.h"
#include "idem/shape/projected_area.h"

namespace idem::shape {
namespace {

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// Width of the body in direction w (unit): h(w) + h(-w).
double width(const ConvexPolyhedron& p, const Vec3& w) {
  double lo = 1e300, hi = -1e300;
  for (const Vec3& v : p.vertices()) {
    lo = std::min(lo, w.dot(v));
    hi = std::max(hi, w.dot(v));
  }
  return hi - lo;
}

// Minimal width of a polytope: attained along a face normal or a cross product of two edges.
double minimalWidth(const ConvexPolyhedron& p) {
  double best = 1e300;
  for (const Vec3& n : p.faceNormals()) best = std::min(best, width(p, n));
  for (const Edge& e : p.edges())
    for (const Edge& f : p.edges()) {
      const Vec3 c =
          (p.vertices()[e[1]] - p.vertices()[e[0]]).cross(p.vertices()[f[1]] - p.vertices()[f[0]]);
      if (c.norm() > 1e-9) best = std::min(best, width(p, c.normalized()));
    }
  return best;
}

// ---------------------------------------------------------------- paperParticleSize

TEST(ShapeParticleSize, PaperSizeOfACubeIsTheHexagonDiagonal) {
  // Axis = body diagonal; the 6 middle vertices lie on two planes normal to it and project
  // onto a regular hexagon of circumradius sqrt(2/3) a (distance of a corner from the
  // diagonal); the middle edges' slabs hold all six, so the largest distance from an edge
  // endpoint is the hexagon's long diagonal 2 sqrt(6)/3 a. No other slab holds more.
  const double a = 0.7;
  EXPECT_NEAR(paperParticleSize(regularSolid(RegularSolid::Cube, a)),
              2.0 * std::sqrt(6.0) / 3.0 * a, 1e-12);
}

TEST(ShapeParticleSize, PaperSizeOfARegularTetrahedronIsItsEdge) {
  // Axis = an edge AB; C and D lie on the mid plane. The slab of edge CD is that plane and
  // holds C and D at distance a; every other candidate is a or a sqrt(3)/2.
  const double a = 1.3;
  EXPECT_NEAR(paperParticleSize(regularSolid(RegularSolid::Tetrahedron, a)), a, 1e-12);
}

TEST(ShapeParticleSize, PaperSizeOfAManyCorneredSphereIsItsDiameter) {
  const ConvexPolyhedron s = randomSpheroidPolyhedron(2000, 1.0, 4);  // r = 1
  const double size = paperParticleSize(s);
  EXPECT_LE(size, 2.0 + 1e-12);  // both points lie within the unit cylinder about the axis
  EXPECT_GT(size, 0.98 * 2.0);
}

TEST(ShapeParticleSize, PaperSizeIsInvariantUnderRigidMotionAndScalesLinearly) {
  const std::vector<Vec3> pts = spheroidSurfacePoints(25, 1.0, 1.5, 8);
  const Mat3 R = Eigen::Quaterniond(0.3, -0.5, 0.2, 0.7).normalized().toRotationMatrix();
  std::vector<Vec3> moved;
  for (const Vec3& p : pts) moved.push_back(R * p + Vec3(1, 2, 3));
  const ConvexPolyhedron a = ConvexPolyhedron::fromPoints(pts);
  const ConvexPolyhedron b = ConvexPolyhedron::fromPoints(moved);
  EXPECT_NEAR(paperParticleSize(a), paperParticleSize(b), 1e-12);
  EXPECT_NEAR(paperParticleSize(a.scaled(1e-3)), 1e-3 * paperParticleSize(a), 1e-15);
  // Each candidate is the axis-normal part of a vertex-to-vertex vector: <= the diameter.
  double diameter = 0.0;
  for (const Vec3& x : a.vertices())
    for (const Vec3& y : a.vertices()) diameter = std::max(diameter, (x - y).norm());
  EXPECT_LE(paperParticleSize(a), diameter);
}

// ---------------------------------------------------------------- squareSieveSize

TEST(SieveSize, CubePassesASquareOfItsSide) {
  const double a = 0.42;
  EXPECT_NEAR(squareSieveSize(regularSolid(RegularSolid::Cube, a)), a, 1e-12);
}

TEST(SieveSize, BoxPassesAlongItsLongestEdgeIncludingTheFortyFiveDegreeCase) {
  // For a <= b <= c the answer is min(b, (a + b)/sqrt(2)): along c the a x b section fits a
  // square of side b axis-aligned or (a + b)/sqrt(2) turned by 45 degrees (smaller when
  // a < (sqrt 2 - 1) b). No tilt does better: the square's sides u, w are orthonormal and
  // the body's width along a unit u is W(u) = a|u_x| + b|u_y| + c|u_z| >= phi(|u_x|) with
  // phi(x) = a x + b sqrt(1 - x^2) concave; u_x^2 + w_x^2 <= 1 so one of them has
  // x <= 1/sqrt 2, where phi >= min(phi(0), phi(1/sqrt 2)) = min(b, (a + b)/sqrt 2).
  struct Case {
    double a, b, c;
  };
  for (const Case& k : {Case{1, 1, 1}, Case{0.5, 1, 2}, Case{0.2, 1, 3}, Case{0.1, 1, 1.05},
                        Case{1, 1, 3}, Case{0.3, 1, 1}, Case{0.41, 1, 1.5}, Case{0.42, 1, 1.5}}) {
    const double expected = std::min(k.b, (k.a + k.b) / std::sqrt(2.0));
    // Input axes shuffled: the answer must not depend on which axis is which.
    EXPECT_NEAR(squareSieveSize(box(k.c, k.a, k.b)), expected, 1e-9)
        << k.a << " x " << k.b << " x " << k.c;
  }
}

TEST(SieveSize, ManyCorneredSpheroidsMatchTheirEllipseSections) {
  // Sphere: d. Prolate (c > a): passes along its axis, circle of diameter 2a -> 2a.
  // Oblate (c < a): passes edge-on; the section is an ellipse (a, c) whose enclosing square
  // at 45 degrees has side sqrt(2 (a^2 + c^2)) < 2a. Inscribed polytopes come out slightly
  // smaller.
  SieveOptions fast;
  fast.latticeDirections = 300;
  fast.refineStarts = 2;
  struct Case {
    double ar, expected;
  };
  for (const Case& k : {Case{1.0, 2.0}, Case{2.0, 2.0}, Case{0.5, std::sqrt(2.0 * 1.25)}}) {
    const ConvexPolyhedron p = randomSpheroidPolyhedron(800, k.ar, 12);
    const double size = squareSieveSize(p, fast);
    EXPECT_LE(size, k.expected * (1 + 1e-12)) << "AR=" << k.ar;
    EXPECT_GT(size, 0.98 * k.expected) << "AR=" << k.ar;
  }
}

TEST(SieveSize, ResultIsACertificateAndBeatsBruteForceSampling) {
  std::mt19937_64 rng(52);
  for (int shape = 0; shape < 6; ++shape) {
    const ConvexPolyhedron p =
        randomSpheroidPolyhedron(25, 0.5 + 0.3 * shape, 200 + shape).scaled(uniform(rng, 0.5, 2));
    const SieveResult r = squareSieve(p);
    // The returned square really holds the projection: widths along U and V <= size.
    EXPECT_NEAR(r.direction.norm(), 1.0, 1e-12);
    EXPECT_NEAR(r.squareAxisU.dot(r.direction), 0.0, 1e-12);
    EXPECT_NEAR(r.squareAxisV.dot(r.squareAxisU), 0.0, 1e-12);
    EXPECT_LE(width(p, r.squareAxisU), r.size * (1 + 1e-12));
    EXPECT_LE(width(p, r.squareAxisV), r.size * (1 + 1e-12));
    // Lower bound: the square's side is at least the body's width along U.
    EXPECT_GE(r.size, minimalWidth(p) * (1 - 1e-12));
    // Brute force over many directions never finds a smaller channel.
    const int n = 20000;
    const double g = M_PI * (3.0 - std::sqrt(5.0));
    double sampled = 1e300;
    for (int i = 0; i < n; ++i) {
      const double z = (i + 0.5) / n, rr = std::sqrt(1 - z * z);
      sampled = std::min(sampled,
                         squareChannelSide(p, Vec3(rr * std::cos(g * i), rr * std::sin(g * i), z)));
    }
    EXPECT_LE(r.size, sampled + 1e-12) << "shape " << shape;
  }
}

TEST(SieveSize, PaperSizeOfACubeExceedsItsSieveSize) {
  const ConvexPolyhedron cube = regularSolid(RegularSolid::Cube, 1.0);
  EXPECT_GT(paperParticleSize(cube), 1.6 * squareSieveSize(cube));
}

}  // namespace
}  // namespace idem::shape
