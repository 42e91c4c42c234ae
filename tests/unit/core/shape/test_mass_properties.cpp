// Mass properties against analytic solids and an independent tetrahedral decomposition.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "idem/shape/convex_hull.h"
#include "idem/shape/mass_properties.h"

namespace idem::shape {
namespace {

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

Mat3 randomRotation(std::mt19937_64& rng) {
  Eigen::Quaterniond q(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1),
                       uniform(rng, -1, 1));
  return q.normalized().toRotationMatrix();
}

// Independent reference: decompose into tetrahedra (reference point, triangle) and use the
// canonical second moment of a tetrahedron, integral r r^T dV = V/20 (sum v v^T + s s^T),
// s = sum of its 4 vertices (Tonon 2004, J. Math. Stat. 1(1)).
MassProperties byTetrahedra(const std::vector<Vec3>& v, const std::vector<Face>& faces) {
  const Vec3 r = v[0];
  double volume = 0.0;
  Vec3 moment = Vec3::Zero();
  Mat3 second = Mat3::Zero();
  for (const Face& f : faces)
    for (std::size_t k = 1; k + 1 < f.size(); ++k) {
      const Vec3 a = v[f[0]] - r, b = v[f[k]] - r, c = v[f[k + 1]] - r;
      const double vol = a.dot(b.cross(c)) / 6.0;
      const Vec3 s = a + b + c;  // + the reference point, which is 0 here
      volume += vol;
      moment += vol * s / 4.0;
      second += vol / 20.0 *
                (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
    }
  MassProperties mp;
  mp.volume = volume;
  const Vec3 c = moment / volume;
  const Mat3 central = second - volume * c * c.transpose();
  mp.inertia = central.trace() * Mat3::Identity() - central;
  mp.centroid = r + c;
  return mp;
}

std::vector<Face> cubeFaces() {  // vertices i = x + 2y + 4z, outward counter-clockwise
  return {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
}

TEST(ShapeMassProperties, RotatedTranslatedBoxMatchesAnalyticInertia) {
  std::mt19937_64 rng(11);
  const double a = 0.3, b = 1.1, c = 2.0;
  const Mat3 R = randomRotation(rng);
  const Vec3 t(5.0, -3.0, 100.0);  // far from the origin: tests the cancellation guard
  std::vector<Vec3> v;
  for (int i = 0; i < 8; ++i)
    v.push_back(
        R * Vec3((i & 1 ? 0.5 : -0.5) * a, (i & 2 ? 0.5 : -0.5) * b, (i & 4 ? 0.5 : -0.5) * c) + t);
  const MassProperties mp = computeMassProperties(v, cubeFaces());
  const double V = a * b * c;
  EXPECT_NEAR(mp.volume, V, 1e-12);
  EXPECT_NEAR((mp.centroid - t).norm(), 0.0, 1e-12);
  const Vec3 diag(V * (b * b + c * c) / 12, V * (a * a + c * c) / 12, V * (a * a + b * b) / 12);
  const Mat3 expected = R * diag.asDiagonal() * R.transpose();
  EXPECT_NEAR((mp.inertia - expected).norm(), 0.0, 1e-12);
}

TEST(ShapeMassProperties, RegularTetrahedronMatchesAnalyticValues) {
  // Regular tetrahedron of edge e: V = e^3 / (6 sqrt 2), isotropic I = m e^2 / 20.
  const std::vector<Vec3> v{{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  const double e = 2.0 * std::sqrt(2.0);
  const std::vector<Face> faces{{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  const MassProperties mp = computeMassProperties(v, faces);
  const double V = e * e * e / (6.0 * std::sqrt(2.0));
  EXPECT_NEAR(mp.volume, V, 1e-12);
  EXPECT_NEAR(mp.centroid.norm(), 0.0, 1e-14);
  EXPECT_NEAR((mp.inertia - V * e * e / 20.0 * Mat3::Identity()).norm(), 0.0, 1e-12);
}

TEST(ShapeMassProperties, ReversedOrientationGivesNegativeVolume) {
  std::vector<Face> faces = cubeFaces();
  for (Face& f : faces) std::reverse(f.begin(), f.end());
  std::vector<Vec3> v;
  for (int i = 0; i < 8; ++i) v.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  EXPECT_NEAR(computeMassProperties(v, faces).volume, -1.0, 1e-14);
}

TEST(ShapeMassProperties, RandomHullsAgreeWithTetrahedralDecomposition) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Vec3> pts;
    for (int i = 0; i < 30; ++i)
      pts.emplace_back(uniform(rng, -1, 2), uniform(rng, 0, 0.5), uniform(rng, -3, 3));
    const PolygonMesh hull = convexHull(pts, 1e-12);
    const MassProperties mp = computeMassProperties(hull.vertices, hull.faces);
    const MassProperties ref = byTetrahedra(hull.vertices, hull.faces);
    EXPECT_GT(mp.volume, 0.0);
    EXPECT_NEAR(mp.volume, ref.volume, 1e-12 * ref.volume);
    EXPECT_NEAR((mp.centroid - ref.centroid).norm(), 0.0, 1e-12);
    EXPECT_NEAR((mp.inertia - ref.inertia).norm(), 0.0, 1e-11 * ref.inertia.norm());
  }
}

TEST(ShapeMassProperties, PrincipalFrameDiagonalisesWithAProperRotation) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const Mat3 R = randomRotation(rng);
    const Vec3 moments(uniform(rng, 1, 2), uniform(rng, 2, 3), uniform(rng, 3, 4));
    const Mat3 I = R * moments.asDiagonal() * R.transpose();
    const PrincipalFrame f = principalFrame(I);
    EXPECT_NEAR((f.moments - moments).norm(), 0.0, 1e-12);
    EXPECT_NEAR(f.axes.determinant(), 1.0, 1e-12);
    EXPECT_NEAR((f.axes.transpose() * f.axes - Mat3::Identity()).norm(), 0.0, 1e-12);
    EXPECT_NEAR((f.axes * f.moments.asDiagonal() * f.axes.transpose() - I).norm(), 0.0, 1e-12);
  }
}

TEST(ShapeMassProperties, PrincipalFrameOfADiagonalTensorIsASignedPermutation) {
  const PrincipalFrame f = principalFrame(Vec3(3.0, 1.0, 2.0).asDiagonal());
  EXPECT_EQ(f.moments, Vec3(1.0, 2.0, 3.0));
  EXPECT_DOUBLE_EQ(f.axes.determinant(), 1.0);
  EXPECT_DOUBLE_EQ(std::abs(f.axes(1, 0)), 1.0);  // smallest moment was on input y
  EXPECT_DOUBLE_EQ(std::abs(f.axes(2, 1)), 1.0);
  EXPECT_DOUBLE_EQ(std::abs(f.axes(0, 2)), 1.0);
  // Isotropic: keep the input axes exactly.
  EXPECT_EQ(principalFrame(2.0 * Mat3::Identity()).axes, Mat3::Identity());
}

}  // namespace
}  // namespace idem::shape
