// ConvexPolyhedron: construction, topology, body frame, validation messages, scaling.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>

#include "idem/shape/convex_hull.h"
#include "idem/shape/convex_polyhedron.h"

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

std::vector<Vec3> randomCloud(std::mt19937_64& rng, int n) {
  std::vector<Vec3> p;
  for (int i = 0; i < n; ++i)
    p.emplace_back(uniform(rng, -1, 1), uniform(rng, -2, 2), uniform(rng, -0.5, 0.5));
  return p;
}

std::string messageOf(const std::vector<Vec3>& pts) {
  try {
    ConvexPolyhedron::fromPoints(pts);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

std::string messageOf(const std::vector<Vec3>& v, const std::vector<Face>& f) {
  try {
    ConvexPolyhedron::fromFaces(v, f);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

// Independent topological and geometric invariants of any convex polyhedron.
void expectValidConvexPolyhedron(const ConvexPolyhedron& p) {
  const int V = static_cast<int>(p.vertices().size());
  const int E = static_cast<int>(p.edges().size());
  const int F = static_cast<int>(p.faces().size());
  EXPECT_EQ(V - E + F, 2) << "Euler characteristic of a convex polyhedron";
  std::map<Edge, int> uses;
  std::set<std::pair<int, int>> directed;
  for (const Face& f : p.faces())
    for (std::size_t k = 0; k < f.size(); ++k) {
      const int a = f[k], b = f[(k + 1) % f.size()];
      ++uses[{std::min(a, b), std::max(a, b)}];
      EXPECT_TRUE(directed.insert({a, b}).second) << "faces consistently oriented";
    }
  EXPECT_EQ(static_cast<int>(uses.size()), E);
  for (const auto& [e, n] : uses) EXPECT_EQ(n, 2);
  const double scale = p.boundingRadius();
  for (std::size_t f = 0; f < p.faces().size(); ++f) {
    const Vec3& n = p.faceNormals()[f];
    EXPECT_NEAR(n.norm(), 1.0, 1e-12);
    const Vec3& a = p.vertices()[p.faces()[f][0]];
    for (const Vec3& v : p.vertices()) EXPECT_LE(n.dot(v - a), 1e-9 * scale) << "outward";
    for (int i : p.faces()[f]) EXPECT_NEAR(n.dot(p.vertices()[i] - a), 0.0, 1e-9 * scale);
    // the right-hand rule around the loop gives the stored normal (counter-clockwise)
    const Face& loop = p.faces()[f];
    const Vec3 turn = (p.vertices()[loop[1]] - a).cross(p.vertices()[loop[2]] - a);
    EXPECT_GT(turn.dot(n), 0.0);
  }
  // Divergence theorem: sum of n_f A_f = 0 for a closed surface.
  Vec3 closure = Vec3::Zero();
  for (std::size_t f = 0; f < p.faces().size(); ++f)
    closure += p.faceAreas()[f] * p.faceNormals()[f];
  EXPECT_NEAR(closure.norm(), 0.0, 1e-12 * p.surfaceArea());
}

TEST(ConvexPolyhedronTest, CubeWithRedundantPointsHasSixQuadFaces) {
  std::vector<Vec3> pts;
  for (int i = 0; i < 8; ++i) pts.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  pts.emplace_back(0.5, 0.5, 0.5);   // interior
  pts.emplace_back(0.5, 0.5, 1.0);   // face centre
  pts.emplace_back(0.5, 0.0, 0.0);   // edge midpoint
  pts.emplace_back(0.0, 0.25, 1.0);  // on an edge
  const ConvexPolyhedron cube = ConvexPolyhedron::fromPoints(pts);
  EXPECT_EQ(cube.vertices().size(), 8u);
  EXPECT_EQ(cube.faces().size(), 6u);
  EXPECT_EQ(cube.edges().size(), 12u);
  for (const Face& f : cube.faces()) EXPECT_EQ(f.size(), 4u);
  EXPECT_NEAR(cube.volume(), 1.0, 1e-14);
  EXPECT_NEAR(cube.surfaceArea(), 6.0, 1e-14);
  EXPECT_NEAR(cube.boundingRadius(), std::sqrt(3.0) / 2.0, 1e-14);
  EXPECT_NEAR((cube.inputCentroid() - Vec3(0.5, 0.5, 0.5)).norm(), 0.0, 1e-14);
  // cube: I = m a^2 / 6 about every centroidal axis
  EXPECT_NEAR((cube.principalMoments() - Vec3::Constant(1.0 / 6.0)).norm(), 0.0, 1e-14);
  expectValidConvexPolyhedron(cube);
}

TEST(ShapeHull, MergeToleranceSeparatesRealPyramidsFromRoundingNoise) {
  std::vector<Vec3> pts;
  for (int i = 0; i < 8; ++i) pts.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  pts.emplace_back(0.5, 0.5, 0.5);  // interior: never a hull vertex
  const double tol = 1e-9 * std::sqrt(3.0);
  // A centre raised by 1e-3 above the top face is a real (flat) pyramid: 4 triangles.
  pts.emplace_back(0.5, 0.5, 1.0 + 1e-3);
  PolygonMesh hull = convexHull(pts, tol);
  EXPECT_EQ(hull.vertices.size(), 9u);
  EXPECT_EQ(hull.faces.size(), 9u);
  EXPECT_EQ(hull.inputIndex.back(), 9);
  // Raised by 1e-12 (below the tolerance) it is noise: merged into the square, then dropped.
  pts.back().z() = 1.0 + 1e-12;
  hull = convexHull(pts, tol);
  EXPECT_EQ(hull.vertices.size(), 8u);
  EXPECT_EQ(hull.faces.size(), 6u);
  EXPECT_EQ(hull.inputIndex, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_NEAR(computeMassProperties(hull.vertices, hull.faces).volume, 1.0, 1e-12);
}

TEST(ConvexPolyhedronTest, BodyFrameIsPrincipalAndCentred) {
  std::mt19937_64 rng(21);
  for (int trial = 0; trial < 10; ++trial) {
    const ConvexPolyhedron p = ConvexPolyhedron::fromPoints(randomCloud(rng, 40));
    expectValidConvexPolyhedron(p);
    // Recompute the mass properties of the stored (body-frame) mesh independently.
    const MassProperties body = computeMassProperties(p.vertices(), p.faces());
    EXPECT_NEAR(body.volume, p.volume(), 1e-12 * p.volume());
    EXPECT_NEAR(body.centroid.norm(), 0.0, 1e-12);
    const Mat3 expected = p.principalMoments().asDiagonal();
    EXPECT_NEAR((body.inertia - expected).norm(), 0.0, 1e-12 * expected.norm());
    EXPECT_LE(p.principalMoments()[0], p.principalMoments()[1]);
    EXPECT_LE(p.principalMoments()[1], p.principalMoments()[2]);
    EXPECT_NEAR(p.rotation().determinant(), 1.0, 1e-12);
  }
}

TEST(ConvexPolyhedronTest, RigidMotionOfTheInputChangesOnlyTheStoredTransform) {
  std::mt19937_64 rng(22);
  const std::vector<Vec3> pts = randomCloud(rng, 30);
  const Mat3 R = randomRotation(rng);
  const Vec3 t(3.0, -1.0, 7.0);
  std::vector<Vec3> moved;
  for (const Vec3& x : pts) moved.push_back(R * x + t);
  const ConvexPolyhedron a = ConvexPolyhedron::fromPoints(pts);
  const ConvexPolyhedron b = ConvexPolyhedron::fromPoints(moved);
  EXPECT_NEAR(a.volume(), b.volume(), 1e-12 * a.volume());
  EXPECT_NEAR((a.principalMoments() - b.principalMoments()).norm(), 0.0,
              1e-11 * a.principalMoments().norm());
  EXPECT_NEAR((b.inputCentroid() - (R * a.inputCentroid() + t)).norm(), 0.0, 1e-12);
  // the input points that toBody() maps onto a body vertex are exactly the hull's corners
  std::size_t matched = 0;
  for (const Vec3& x : moved) {
    const Vec3 body = b.toBody(x);
    for (const Vec3& v : b.vertices()) matched += (v - body).norm() < 1e-12;
  }
  EXPECT_EQ(matched, b.vertices().size());
  EXPECT_EQ(a.vertices().size(), b.vertices().size());
}

TEST(ConvexPolyhedronTest, DensityScalesMassAndInertia) {
  std::mt19937_64 rng(23);
  const ConvexPolyhedron p = ConvexPolyhedron::fromPoints(randomCloud(rng, 20));
  const double rho = 2650.0;  // Table 3
  EXPECT_DOUBLE_EQ(p.mass(rho), rho * p.volume());
  EXPECT_NEAR((p.inertiaTensor(rho) - rho * Mat3(p.principalMoments().asDiagonal())).norm(), 0.0,
              1e-12 * rho);
}

TEST(ConvexPolyhedronTest, ScalingFollowsDimensionalAnalysis) {
  std::mt19937_64 rng(24);
  const ConvexPolyhedron p = ConvexPolyhedron::fromPoints(randomCloud(rng, 20));
  const double f = 1e-3;  // millimetre particles
  const ConvexPolyhedron q = p.scaled(f);
  EXPECT_NEAR(q.volume(), p.volume() * f * f * f, 1e-14 * q.volume());
  EXPECT_NEAR(q.surfaceArea(), p.surfaceArea() * f * f, 1e-14 * q.surfaceArea());
  EXPECT_NEAR(q.principalMoments()[2], p.principalMoments()[2] * std::pow(f, 5),
              1e-12 * q.principalMoments()[2]);
  EXPECT_NEAR(q.boundingRadius(), p.boundingRadius() * f, 1e-16);
  // and a rebuilt copy of the scaled vertices agrees (so scaled() skipped nothing)
  const ConvexPolyhedron rebuilt = ConvexPolyhedron::fromPoints(q.vertices());
  EXPECT_NEAR(rebuilt.volume(), q.volume(), 1e-12 * q.volume());
  EXPECT_NEAR((rebuilt.principalMoments() - q.principalMoments()).norm(), 0.0,
              1e-10 * q.principalMoments().norm());
  const ConvexPolyhedron d = p.scaledToEquivalentDiameter(0.7e-3);
  EXPECT_NEAR(d.equivalentDiameter(), 0.7e-3, 1e-15);
  EXPECT_NEAR(d.volume(), M_PI * std::pow(0.7e-3, 3) / 6.0, 1e-12 * d.volume());
  EXPECT_THROW(p.scaled(0.0), std::invalid_argument);
  EXPECT_THROW(p.scaledToEquivalentDiameter(-1.0), std::invalid_argument);
}

TEST(ConvexPolyhedronTest, EquivalentDiameterOfUnitVolume) {
  EXPECT_NEAR(equivalentDiameter(M_PI / 6.0), 1.0, 1e-15);  // V = pi d^3 / 6
}

TEST(ConvexPolyhedronTest, RejectsBadPointCloudsWithAClearMessage) {
  const std::vector<Vec3> tet{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  EXPECT_NE(messageOf({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}).find("got 3 points"), std::string::npos);
  auto withPoint = [&](const Vec3& p) {
    std::vector<Vec3> v = tet;
    v.push_back(p);
    return v;
  };
  EXPECT_NE(messageOf(withPoint({std::nan(""), 0, 0})).find("point 4 has a non-finite"),
            std::string::npos);
  EXPECT_NE(
      messageOf(withPoint({std::numeric_limits<double>::infinity(), 0, 0})).find("non-finite"),
      std::string::npos);
  EXPECT_NE(messageOf(withPoint({1e-12, 0, 0})).find("points 0 and 4 coincide"), std::string::npos);
  EXPECT_NE(messageOf({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}}).find("collinear"),
            std::string::npos);
  EXPECT_NE(messageOf({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.3, 0.2, 0}}).find("coplanar"),
            std::string::npos);
  // A sliver: coplanar beyond the 1e-9 tolerance, but with a negligible volume.
  EXPECT_NE(messageOf({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 1e-7}}).find("below the accepted"),
            std::string::npos);
  // Every message says what is accepted.
  EXPECT_NE(messageOf({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}).find("at least 4"), std::string::npos);
}

TEST(ConvexPolyhedronTest, FromFacesAcceptsAConvexMeshInEitherOrientation) {
  std::vector<Vec3> v;
  for (int i = 0; i < 8; ++i) v.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  std::vector<Face> faces{{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                          {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  EXPECT_NEAR(ConvexPolyhedron::fromFaces(v, faces).volume(), 1.0, 1e-14);
  for (Face& f : faces) std::reverse(f.begin(), f.end());
  EXPECT_NEAR(ConvexPolyhedron::fromFaces(v, faces).volume(), 1.0, 1e-14);
}

TEST(ConvexPolyhedronTest, FromFacesRejectsNonConvexOpenAndBrokenMeshes) {
  std::vector<Vec3> v;
  for (int i = 0; i < 8; ++i) v.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  // Triangulated cube (so a moved vertex keeps the faces planar), then push vertex 7 in.
  const std::vector<Face> tri{{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                              {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  EXPECT_NEAR(ConvexPolyhedron::fromFaces(v, tri).volume(), 1.0, 1e-14);
  std::vector<Vec3> dented = v;
  dented[7] = Vec3(0.6, 0.6, 0.6);
  const std::string nonConvex = messageOf(dented, tri);
  EXPECT_NE(nonConvex.find("non-convex"), std::string::npos) << nonConvex;
  EXPECT_NE(nonConvex.find("vertex"), std::string::npos) << nonConvex;
  std::vector<Face> open(tri.begin(), tri.end() - 1);
  EXPECT_NE(messageOf(v, open).find("used by 1 face"), std::string::npos);
  std::vector<Face> badIndex = tri;
  badIndex[0][0] = 8;
  EXPECT_NE(messageOf(v, badIndex).find("refers to vertex 8"), std::string::npos);
  std::vector<Vec3> extra = v;
  extra.emplace_back(0.5, 0.5, 0.5);
  EXPECT_NE(messageOf(extra, tri).find("vertex 8 is not used"), std::string::npos);
}

}  // namespace
}  // namespace idem::shape
