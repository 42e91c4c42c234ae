// Projected area: analytic cube values, face sum vs projected hull, sphere, Cauchy.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "idem/shape/generators.h"
#include "idem/shape/projected_area.h"
#include "idem/shape/shapes_file.h"

namespace idem::shape {
namespace {

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

Eigen::Quaterniond randomQuaternion(std::mt19937_64& rng) {
  return Eigen::Quaterniond(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1),
                            uniform(rng, -1, 1))
      .normalized();
}

// Deterministic, nearly uniform directions on the whole sphere (Fibonacci lattice).
std::vector<Vec3> fibonacciSphere(int n) {
  std::vector<Vec3> d;
  const double g = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / n, r = std::sqrt(1.0 - z * z);
    d.emplace_back(r * std::cos(g * i), r * std::sin(g * i), z);
  }
  return d;
}

TEST(ProjectedArea, CubeAlongFaceNormalAndBodyDiagonal) {
  const double a = 0.3;
  const ConvexPolyhedron cube = regularSolid(RegularSolid::Cube, a);
  const Mat3 I = Mat3::Identity();
  for (const Vec3& d : {Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(0, 0, 2)}) {
    EXPECT_NEAR(projectedArea(cube, I, d), a * a, 1e-15);
    EXPECT_NEAR(projectedAreaOfHull(cube, I, d), a * a, 1e-15);
  }
  EXPECT_NEAR(projectedArea(cube, I, Vec3(1, 1, 1)), std::sqrt(3.0) * a * a, 1e-15);
  EXPECT_NEAR(projectedAreaOfHull(cube, I, Vec3(1, -1, 1)), std::sqrt(3.0) * a * a, 1e-15);
}

TEST(ProjectedArea, RotatedBoxMatchesItsAnalyticShadow) {
  // A box with edges a_i along body axes e_i casts A(d) = sum_i |d . R e_i| A_i, A_i the area
  // of the faces normal to e_i.
  std::mt19937_64 rng(41);
  const ConvexPolyhedron b = box(0.5, 1.0, 2.0);
  Vec3 extent = Vec3::Zero();
  for (const Vec3& v : b.vertices()) extent = extent.cwiseMax(2.0 * v.cwiseAbs());
  const Vec3 faceArea(extent.y() * extent.z(), extent.x() * extent.z(), extent.x() * extent.y());
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Quaterniond q = randomQuaternion(rng);
    const Vec3 d = Vec3(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
    const Vec3 db = q.conjugate() * d.normalized();
    const double expected = db.cwiseAbs().dot(faceArea);
    EXPECT_NEAR(projectedArea(b, q, d), expected, 1e-13);
    EXPECT_NEAR(projectedAreaOfHull(b, q.toRotationMatrix(), d), expected, 1e-13);
  }
}

TEST(ProjectedArea, FaceSumEqualsProjectedHullOnRandomParticles) {
  std::mt19937_64 rng(42);
  for (int shape = 0; shape < 10; ++shape) {
    const ConvexPolyhedron p = randomSpheroidPolyhedron(25, 0.5 + 0.15 * shape, 100 + shape);
    for (int trial = 0; trial < 50; ++trial) {
      const Mat3 R = randomQuaternion(rng).toRotationMatrix();
      const Vec3 d(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
      const double hull = projectedAreaOfHull(p, R, d);
      EXPECT_NEAR(projectedArea(p, R, d), hull, 1e-12 * hull);
    }
  }
}

TEST(ProjectedArea, ManyCorneredSphereCastsPiRSquared) {
  const ConvexPolyhedron s = randomSpheroidPolyhedron(4000, 1.0, 9);  // r = 1
  std::mt19937_64 rng(43);
  for (int trial = 0; trial < 10; ++trial) {
    const Vec3 d(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
    const double area = projectedAreaOfHull(s, Mat3::Identity(), d);
    EXPECT_LT(area, M_PI);  // inscribed
    EXPECT_NEAR(area, M_PI, 0.01 * M_PI);
  }
}

TEST(ProjectedArea, MeanShadowIsAQuarterOfTheSurface) {
  // Cauchy's formula, checked with the hull method (the face sum satisfies it identically).
  for (const ConvexPolyhedron& p :
       {randomSpheroidPolyhedron(25, 0.5, 1), randomSpheroidPolyhedron(25, 2.0, 2),
        box(0.2, 1.0, 3.0), regularSolid(RegularSolid::Tetrahedron, 1.0)}) {
    const std::vector<Vec3> dirs = fibonacciSphere(20000);
    double mean = 0.0;
    for (const Vec3& d : dirs) mean += projectedAreaOfHull(p, Mat3::Identity(), d);
    mean /= static_cast<double>(dirs.size());
    EXPECT_NEAR(mean, p.surfaceArea() / 4.0, 1e-3 * p.surfaceArea() / 4.0);
  }
}

TEST(ProjectedArea, TheCouplingsFormIsThePolyhedronsUnderRandomRotations) {
  // face area vectors + quaternion (what idemFoam has) against the polyhedron + rotation
  // matrix; the quaternion's conjugate rotation against Eigen's.
  std::mt19937_64 rng(44);
  for (int shape = 0; shape < 5; ++shape) {
    const ConvexPolyhedron p = randomSpheroidPolyhedron(25, 0.6 + 0.3 * shape, 200 + shape);
    const std::vector<Vec3> a = faceAreaVectors(p);
    for (int trial = 0; trial < 50; ++trial) {
      const Eigen::Quaterniond q = randomQuaternion(rng);
      const Vec3 d =
          Vec3(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)).normalized();
      EXPECT_TRUE(worldToBody(q, d).isApprox(q.conjugate() * d, 1e-14));
      const double hull = projectedAreaOfHull(p, q.toRotationMatrix(), d);
      EXPECT_NEAR(projectedArea(a, q, d), hull, 1e-12 * hull);
      EXPECT_NEAR(projectedArea(a, q, d), projectedArea(p, q.toRotationMatrix(), d), 1e-14 * hull);
    }
    EXPECT_NEAR(meanProjectedArea(a), p.surfaceArea() / 4, 1e-14 * p.surfaceArea());
  }
}

TEST(ProjectedArea, RejectsAZeroDirection) {
  const ConvexPolyhedron cube = regularSolid(RegularSolid::Cube, 1.0);
  EXPECT_THROW(projectedArea(cube, Mat3::Identity(), Vec3::Zero()), std::invalid_argument);
}

}  // namespace
}  // namespace idem::shape
