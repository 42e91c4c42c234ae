// Sphere against a convex polyhedron (spherePolyhedronContact): analytic box answers, on a
// face, an edge, a corner, with the centre inside, under random poses, and the touching point.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "idem/narrowphase/sphere_polyhedron.h"
#include "idem/shape/generators.h"
#include "placement.h"

namespace idem::narrowphase {
namespace {

using testing::placed;
using testing::randomRotation;
using testing::uniform;


// Analytic closest point of an axis-aligned box of half extents h (centred at 0) to p.
struct BoxAnswer {
  double distance;  // signed: < 0 inside
  Vec3 closest;
  Vec3 normal;
  int clamped;      // number of coordinates clamped (outside): 1 face, 2 edge, 3 corner
};
BoxAnswer boxAnswer(const Vec3& p, const Vec3& h) {
  BoxAnswer a;
  Vec3 q = p;
  a.clamped = 0;
  for (int k = 0; k < 3; ++k)
    if (std::abs(p[k]) > h[k]) {
      q[k] = std::copysign(h[k], p[k]);
      ++a.clamped;
    }
  if (a.clamped > 0) {
    a.distance = (p - q).norm();
    a.closest = q;
    a.normal = (p - q) / a.distance;
    return a;
  }
  int k = 0;  // inside: the nearest face
  for (int m = 1; m < 3; ++m)
    if (h[m] - std::abs(p[m]) < h[k] - std::abs(p[k])) k = m;
  a.distance = -(h[k] - std::abs(p[k]));
  a.closest = p;
  a.closest[k] = std::copysign(h[k], p[k]);
  a.normal = Vec3::Zero();
  a.normal[k] = std::copysign(1.0, p[k]);
  return a;
}

TEST(SpherePolyhedron, SphereOnACubeFace) {
  const shape::ConvexPolyhedron cube = shape::box(1.0, 1.0, 1.0);
  const Body b = placed(cube, Vec3::Zero());
  const double r = 0.1;
  const Vec3 c(0.2, -0.1, 0.5 + r - 0.01);  // 0.01 into the top face
  const ContactResult res = spherePolyhedronContact(c, r, b);
  EXPECT_EQ(res.status, ContactStatus::Colliding);
  EXPECT_NEAR(res.overlap, 0.01, 1e-15);
  EXPECT_NEAR((res.normal - Vec3::UnitZ()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((res.witnessJ - Vec3(0.2, -0.1, 0.5)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((res.contactPoint - Vec3(0.2, -0.1, 0.495)).norm(), 0.0, 1e-15);
  EXPECT_EQ(res.type, ContactType::VertexFace);
}

TEST(SpherePolyhedron, SphereOnACubeEdge) {
  const shape::ConvexPolyhedron cube = shape::box(1.0, 1.0, 1.0);
  const Body b = placed(cube, Vec3::Zero());
  const double r = 0.1;
  const Vec3 c(0.5 + 0.05, 0.5 + 0.05, 0.3);  // distance 0.05 sqrt 2 from the edge x=y=0.5
  const ContactResult res = spherePolyhedronContact(c, r, b);
  EXPECT_EQ(res.status, ContactStatus::Colliding);
  EXPECT_NEAR(res.overlap, r - 0.05 * std::sqrt(2.0), 1e-15);
  EXPECT_NEAR((res.normal - Vec3(1, 1, 0).normalized()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((res.witnessJ - Vec3(0.5, 0.5, 0.3)).norm(), 0.0, 1e-15);
  EXPECT_EQ(res.type, ContactType::VertexEdge);
}

TEST(SpherePolyhedron, SphereOnACubeCorner) {
  const shape::ConvexPolyhedron cube = shape::box(1.0, 1.0, 1.0);
  const Body b = placed(cube, Vec3::Zero());
  const double r = 0.1;
  const Vec3 c(-0.54, 0.54, -0.54);  // distance 0.04 sqrt 3 from the corner (-.5, .5, -.5)
  const ContactResult res = spherePolyhedronContact(c, r, b);
  EXPECT_EQ(res.status, ContactStatus::Colliding);
  EXPECT_NEAR(res.overlap, r - 0.04 * std::sqrt(3.0), 1e-15);
  EXPECT_NEAR((res.normal - Vec3(-1, 1, -1).normalized()).norm(), 0.0, 1e-14);
  EXPECT_NEAR((res.witnessJ - Vec3(-0.5, 0.5, -0.5)).norm(), 0.0, 1e-15);
  EXPECT_EQ(res.type, ContactType::VertexVertex);
}

TEST(SpherePolyhedron, CentreInsideTheCubeUsesTheNearestFace) {
  const shape::ConvexPolyhedron cube = shape::box(1.0, 1.0, 1.0);
  const Body b = placed(cube, Vec3::Zero());
  const double r = 0.1;
  const ContactResult res = spherePolyhedronContact(Vec3(0.3, 0.1, -0.05), r, b);
  EXPECT_EQ(res.status, ContactStatus::Colliding);
  EXPECT_NEAR(res.overlap, r + 0.2, 1e-15);  // the centre is 0.2 below the face x = 0.5
  EXPECT_NEAR((res.normal - Vec3::UnitX()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((res.witnessJ - Vec3(0.5, 0.1, -0.05)).norm(), 0.0, 1e-15);
  EXPECT_EQ(res.type, ContactType::VertexFace);
}

TEST(SpherePolyhedron, MatchesTheAnalyticBoxUnderRandomPoses) {
  // box 1 x 0.5 x 2 under random rotations and translations, centres inside and outside
  std::mt19937_64 rng(20261212);
  const shape::ConvexPolyhedron box = shape::box(1.0, 0.5, 2.0);
  const Vec3 h(0.5, 0.25, 1.0);
  int kinds[4] = {0, 0, 0, 0};
  for (int trial = 0; trial < 4000; ++trial) {
    const Quat Q = randomRotation(rng);
    const Vec3 at(uniform(rng, -5, 5), uniform(rng, -5, 5), uniform(rng, -5, 5));
    const Body b = placed(box, at, Q);
    const Vec3 local(uniform(rng, -0.9, 0.9), uniform(rng, -0.6, 0.6), uniform(rng, -1.4, 1.4));
    const double r = uniform(rng, 0.05, 0.6);
    const BoxAnswer want = boxAnswer(local, h);
    ++kinds[want.clamped];
    const ContactResult res = spherePolyhedronContact(at + Q * local, r, b);
    ASSERT_NEAR(res.overlap, r - want.distance, 1e-12) << "trial " << trial;
    ASSERT_NEAR((res.normal - Q * want.normal).norm(), 0.0, 1e-9) << "trial " << trial;
    ASSERT_NEAR((res.witnessJ - (at + Q * want.closest)).norm(), 0.0, 1e-12) << "trial " << trial;
    // the penetration vector and the contact point in the middle of the overlap
    ASSERT_NEAR((res.witnessJ - res.witnessI - res.overlap * res.normal).norm(), 0.0, 1e-12);
    ASSERT_NEAR((res.contactPoint - 0.5 * (res.witnessI + res.witnessJ)).norm(), 0.0, 1e-12);
    const ContactType type = want.clamped == 3   ? ContactType::VertexVertex
                             : want.clamped == 2 ? ContactType::VertexEdge
                                                 : ContactType::VertexFace;
    ASSERT_EQ(res.type, type) << "trial " << trial;
  }
  for (int k = 0; k < 4; ++k) EXPECT_GT(kinds[k], 100) << k << " coordinates clamped";
}

TEST(SpherePolyhedron, SweepThroughTouchingSwitchesAtTheAnalyticStep) {
  // a sphere approaching a face along -x in steps of 1e-3: Colliding from the first step whose
  // centre is nearer than 0.5 + r, Separated before
  const shape::ConvexPolyhedron cube = shape::box(1.0, 1.0, 1.0);
  const Body b = placed(cube, Vec3::Zero());
  const double r = 0.25;
  for (int k = 0; k <= 100; ++k) {
    const double x = 0.8 - 1e-3 * k + 5e-4;  // never exactly touching
    const ContactResult res = spherePolyhedronContact(Vec3(x, 0.1, 0.2), r, b);
    const bool expected = x < 0.5 + r;
    EXPECT_EQ(res.status == ContactStatus::Colliding, expected) << "x = " << x;
    EXPECT_EQ(res.status == ContactStatus::Separated, !expected) << "x = " << x;
    EXPECT_NEAR(res.overlap, 0.5 + r - x, 1e-15);
  }
}

TEST(SpherePolyhedron, ContinuousAcrossFaceEdgeAndCornerRegions) {
  // a sphere circling a random polyhedron at a fixed distance from its centre: overlap and
  // normal change by O(step) between neighbouring positions (no jump at region boundaries)
  const shape::ConvexPolyhedron s =
      shape::randomSpheroidPolyhedron(25, 1.0, 7).scaledToEquivalentDiameter(1.0);
  Body b;
  b.shape = &s;
  const double rho = 0.75, r = 0.3, step = 1e-4;
  ASSERT_LT(s.boundingRadius(), rho - 0.1);  // the centre stays outside, >= 0.1 away
  double lastOverlap = 0.0;
  Vec3 lastNormal = Vec3::Zero();
  for (int k = 0; k <= 60000; ++k) {
    const double t = step * k;
    const Vec3 c = rho * Vec3(std::cos(t) * std::cos(0.3 * t), std::sin(t) * std::cos(0.3 * t),
                              std::sin(0.3 * t));
    const ContactResult res = spherePolyhedronContact(c, r, b);
    if (k > 0) {
      ASSERT_LT(std::abs(res.overlap - lastOverlap), 2.0 * rho * step) << "t = " << t;
      // the normal turns by at most the angle the centre moves as seen from the closest point
      ASSERT_LT((res.normal - lastNormal).norm(), 2e-3) << "t = " << t;
    }
    lastOverlap = res.overlap;
    lastNormal = res.normal;
  }
}

}  // namespace
}  // namespace idem::narrowphase
