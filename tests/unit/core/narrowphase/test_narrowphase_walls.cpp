// Polyhedron against a plane and the inside of a z-cylinder: analytic vertex depths.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "idem/narrowphase/contact_manifold.h"
#include "idem/narrowphase/walls.h"
#include "idem/shape/generators.h"
#include "placement.h"

namespace idem::narrowphase {
namespace {

using testing::placed;
using testing::randomRotation;
using testing::uniform;


TEST(NarrowPhaseWalls, PlaneDepthIsTheLowestCornerOfARotatedBox) {
  // box with half extents h rotated by R: lowest point along n is c.n - sum_k h_k |n . R e_k|
  std::mt19937_64 rng(71);
  const shape::ConvexPolyhedron b = shape::box(1.0, 0.5, 2.0);
  const Vec3 h(0.5, 0.25, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Quat Q = randomRotation(rng);
    const Mat3 R = Q.toRotationMatrix();
    const Vec3 n =
        Vec3(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, 0.2, 1)).normalized();
    const PlaneWall wall{Vec3(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)), n};
    double reach = 0.0;
    for (int k = 0; k < 3; ++k) reach += h[k] * std::abs(n.dot(R.col(k)));
    const double depth = uniform(rng, -0.1, 0.1);
    const Vec3 c = wall.point + (reach - depth) * n + Vec3(0.3, -0.2, 0.1).cross(n);
    const ContactResult r = planeContact(placed(b, c, Q), wall);
    EXPECT_NEAR(r.overlap, depth, 1e-12);
    EXPECT_EQ(r.status, depth > 0 ? ContactStatus::Colliding : ContactStatus::Separated);
    EXPECT_NEAR((r.normal - n).norm(), 0.0, 1e-15);
    if (depth > 0) {  // the contact point lies s_n / 2 beyond the wall plane
      EXPECT_NEAR(n.dot(r.contactPoint - wall.point), -0.5 * depth, 1e-12);
      EXPECT_NEAR(n.dot(r.witnessI - wall.point), -depth, 1e-12);
    }
  }
}

TEST(NarrowPhaseWalls, FlatFaceOnPlaneActsAtTheFaceCentroidUnderTinyTilts) {
  const shape::ConvexPolyhedron b = shape::box(2.0, 1.0, 0.5);
  const double s = 1e-4;
  const PlaneWall floor{Vec3(0, 0, 0), Vec3::UnitZ()};
  const ContactResult r = planeContact(placed(b, Vec3(0.4, -0.3, 0.25 - s)), floor);
  ASSERT_EQ(r.status, ContactStatus::Colliding);
  EXPECT_EQ(r.type, ContactType::FaceFace);
  EXPECT_NEAR((r.contactPoint - Vec3(0.4, -0.3, -0.5 * s)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(r.contactArea, 2.0, 1e-12);
  for (double angle : {1e-9, 1e-7, 1e-6}) {
    const Quat tilt(Eigen::AngleAxisd(angle, Vec3(1, 1, 0).normalized()));
    const ContactResult t = planeContact(placed(b, Vec3(0.4, -0.3, 0.25 - s), tilt), floor);
    EXPECT_NEAR((t.contactPoint - Vec3(0.4, -0.3, -0.5 * t.overlap)).norm(), 0.0, 10 * angle)
        << angle;
  }
  // vertex first: the section is a small triangle around the corner
  const Quat corner = Quat::FromTwoVectors(Vec3(1, 1, 1).normalized(), -Vec3::UnitZ());
  const shape::ConvexPolyhedron cube = shape::box(1.0, 1.0, 1.0);
  const ContactResult v =
      planeContact(placed(cube, Vec3(0.1, 0.2, std::sqrt(0.75) - s), corner), floor);
  ASSERT_EQ(v.status, ContactStatus::Colliding);
  EXPECT_EQ(v.type, ContactType::VertexFace);
  EXPECT_NEAR(v.overlap, s, 1e-12);
  EXPECT_NEAR((v.contactPoint - Vec3(0.1, 0.2, -0.5 * s)).norm(), 0.0, 1e-9);  // corner on the axis
}

TEST(NarrowPhaseWalls, ExactlyTouchingPlaneIsTouching) {
  const shape::ConvexPolyhedron cube = shape::box(1.0, 1.0, 1.0);
  const ContactResult r = planeContact(placed(cube, Vec3(0.2, 0.1, 0.5)), PlaneWall{});
  EXPECT_EQ(r.status, ContactStatus::Touching);
  EXPECT_TRUE(r.contactPoint.allFinite());
  EXPECT_NEAR(r.overlap, 0.0, 1e-15);
}

TEST(NarrowPhaseWalls, CylinderDepthIsTheFarthestCorner) {
  // cube of side a centred at (x0, 0, z0) inside a cylinder of radius R: the corners
  // (x0 + a/2, +-a/2, .) are farthest, at radius sqrt((x0 + a/2)^2 + a^2/4)
  const shape::ConvexPolyhedron cube = shape::box(1.0, 1.0, 1.0);
  const CylinderWall wall{2.0, 0.0, 0.0};
  for (double x0 : {1.0, 1.4, 1.45, 1.5}) {
    const ContactResult r = cylinderContact(placed(cube, Vec3(x0, 0.0, 0.3)), wall);
    const double depth = std::hypot(x0 + 0.5, 0.5) - 2.0;
    EXPECT_NEAR(r.overlap, depth, 1e-12) << x0;
    EXPECT_EQ(r.status, depth > 0 ? ContactStatus::Colliding : ContactStatus::Separated) << x0;
    if (depth > 0) {
      EXPECT_NEAR((r.normal - (-Vec3::UnitX())).norm(), 0.0, 1e-12) << x0;  // symmetric in y
      EXPECT_NEAR(r.contactPoint.y(), 0.0, 1e-12);
      EXPECT_NEAR(r.contactPoint.z(), 0.3, 1e-12);
      EXPECT_NEAR(r.contactPoint.x(), 2.0 + 0.5 * depth, 1e-12);
      EXPECT_EQ(r.type, ContactType::FaceFace);  // the face x = x0 + a/2 faces the wall
    }
  }
  // off-centre axis and random orientation: depth = max over corners of the radial excess
  std::mt19937_64 rng(72);
  const CylinderWall shifted{1.5, 0.3, -0.2};
  for (int trial = 0; trial < 100; ++trial) {
    const Quat Q = randomRotation(rng);
    const Mat3 R = Q.toRotationMatrix();
    const Vec3 c(uniform(rng, -0.6, 1.2), uniform(rng, -0.9, 0.5), uniform(rng, -1, 1));
    double depth = -INFINITY;
    for (int sx : {-1, 1})
      for (int sy : {-1, 1})
        for (int sz : {-1, 1}) {
          const Vec3 x = c + R * Vec3(0.5 * sx, 0.5 * sy, 0.5 * sz);
          depth = std::max(depth, std::hypot(x.x() - 0.3, x.y() + 0.2) - 1.5);
        }
    const ContactResult r = cylinderContact(placed(cube, c, Q), shifted);
    EXPECT_NEAR(r.overlap, depth, 1e-12);
    EXPECT_TRUE(r.normal.allFinite() && r.contactPoint.allFinite());
    EXPECT_NEAR(r.normal.z(), 0.0, 1e-15);
  }
}

TEST(NarrowPhaseWalls, CrossSectionsIntegrateToTheVolume) {
  // Cavalieri: the areas of the sections by parallel planes, integrated over the height,
  // give the volume (from the shape's own mass properties, an independent computation); and
  // every section point lies on its plane. Shapes of the paper's aspect ratios, random
  // orientations and plane directions; the sections come from the flood fill from the lowest
  // vertex (contact_manifold.cpp), so deep cuts are covered as well as shallow ones.
  std::mt19937_64 rng(47);
  for (double ar : {0.5, 1.0, 2.0}) {
    const shape::ConvexPolyhedron s = shape::randomSpheroidPolyhedron(25, ar, 9);
    for (int trial = 0; trial < 5; ++trial) {
      const Vec3 x(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
      const Body b = placed(s, x, randomRotation(rng));
      const Mat3 R = rotationOf(b);
      const Vec3 n = Vec3(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)).normalized();
      double lo = INFINITY, hi = -INFINITY;
      for (int k = 0; k < static_cast<int>(s.vertices().size()); ++k) {
        const double h = n.dot(vertexWorld(b, R, k));
        lo = std::min(lo, h), hi = std::max(hi, h);
      }
      const int slices = 2000;  // midpoint rule: error ~ (height / slices)^2
      double volume = 0.0;
      for (int k = 0; k < slices; ++k) {
        const double h = lo + (k + 0.5) * (hi - lo) / slices;
        const std::vector<Vec3> section = crossSection(b, R, h * n, n);
        for (const Vec3& q : section) EXPECT_NEAR(n.dot(q), h, 1e-12) << ar << " " << trial;
        double area = 0.0;
        polygonCentroid(section, area);
        volume += area * (hi - lo) / slices;
      }
      EXPECT_NEAR(volume / s.volume(), 1.0, 1e-5) << "AR " << ar << " trial " << trial;
    }
  }
}

}  // namespace
}  // namespace idem::narrowphase

// The vertex-spring sum of fix wall/polyhedron against independent expectations: one corner is
// one Hertz spring; a face is its corners' springs; and the total force and moment are the
// gradient of U = sum 2/5 K d^{5/2} (checked by finite differences of U).
namespace {
double springEnergy(const idem::narrowphase::Body& b, const idem::narrowphase::PlaneWall& w) {
  double u = 0.0;
  const Eigen::Matrix3d R = b.pose.orientation.toRotationMatrix();
  for (const auto& v : b.shape->vertices()) {
    const double d = -w.normal.dot(R * v + b.pose.position - w.point);
    if (d > 0.0) u += 0.4 * d * d * std::sqrt(d);  // K = 1
  }
  return u;
}
}  // namespace

TEST(NarrowPhaseWalls, VertexSpringSumIsTheGradientOfTheCornerSprings) {
  using namespace idem::narrowphase;
  const auto cube = idem::shape::regularSolid(idem::shape::RegularSolid::Cube, 1.0);
  const PlaneWall floor{Vec3::Zero(), Vec3::UnitZ()};
  // a face flat on the floor, 1e-3 deep: four equal springs, centre of the face
  Body flat{&cube, Pose{Vec3(0.2, -0.1, 0.5 - 1e-3), Quat::Identity()}};
  const VertexSpringSum f = vertexSpringSum(flat, floor);
  EXPECT_EQ(f.vertices, 4);
  EXPECT_NEAR(f.effectiveDepth, std::cbrt(16.0) * 1e-3, 1e-15);  // (4 d^{3/2})^{2/3}
  EXPECT_NEAR((f.loadCentre - Vec3(0.2, -0.1, -1e-3)).norm(), 0.0, 1e-12);
  // a tilted cube: total force K s^{3/2} = -dU/dz and moment ((c - x) x n) K s^{3/2} = -dU/dtheta
  const Quat q = Quat(Eigen::AngleAxisd(0.3, Vec3(1, 2, 0.5).normalized()));
  Body tilted{&cube, Pose{Vec3(0.0, 0.0, 0.62), q}};
  const VertexSpringSum t = vertexSpringSum(tilted, floor);
  ASSERT_GT(t.vertices, 0);
  const double force = t.effectiveDepth * std::sqrt(t.effectiveDepth);
  const double h = 1e-7;
  Body up = tilted, down = tilted;
  up.pose.position.z() += h;
  down.pose.position.z() -= h;
  const double dUdz = (springEnergy(up, floor) - springEnergy(down, floor)) / (2 * h);
  EXPECT_NEAR(-dUdz, force, 1e-6 * force);
  const Vec3 moment = (t.loadCentre - tilted.pose.position).cross(Vec3::UnitZ()) * force;
  for (int axis = 0; axis < 3; ++axis) {
    Body plus = tilted, minus = tilted;
    plus.pose.orientation = Quat(Eigen::AngleAxisd(h, Vec3::Unit(axis))) * q;
    minus.pose.orientation = Quat(Eigen::AngleAxisd(-h, Vec3::Unit(axis))) * q;
    const double dUdtheta = (springEnergy(plus, floor) - springEnergy(minus, floor)) / (2 * h);
    EXPECT_NEAR(-dUdtheta, moment[axis], 1e-6 * force) << "axis " << axis;
  }
}

namespace idem::narrowphase {
namespace {

using testing::placed;
using testing::randomRotation;
using testing::uniform;

// A box rotated by R, its centre at height z over the floor: its lowest corner is at
// z - sum_k h_k |e_z . R e_k| (h the half extents), so its depth is known without the code.
double lowestCornerDepth(const Mat3& R, const Vec3& half, double z) {
  double reach = 0.0;
  for (int k = 0; k < 3; ++k) reach += half[k] * std::abs(R(2, k));
  return reach - z;
}
}  // namespace

TEST(NarrowPhaseWalls, PlaneSpringContactIsTheSpringSumWhereTheLowestCornerPenetrates) {
  std::mt19937_64 rng(2026);
  const shape::ConvexPolyhedron box = shape::box(1.0, 0.6, 0.3);
  const Vec3 half(0.5, 0.3, 0.15);
  const PlaneWall floor{Vec3(0.3, -0.2, 0.1), Vec3::UnitZ()};
  int colliding = 0, apart = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Quat Q = randomRotation(rng);
    const double reach = lowestCornerDepth(Q.toRotationMatrix(), half, 0.0);
    // centre heights from 2 % above touching to 2 % of the reach below it
    const double z = floor.point.z() + reach * uniform(rng, 0.98, 1.02);
    const Body b = placed(box, Vec3(uniform(rng, -1, 1), uniform(rng, -1, 1), z), Q);
    const double depth = lowestCornerDepth(Q.toRotationMatrix(), half, z - floor.point.z());
    const ContactResult r = planeSpringContact(b, floor);
    EXPECT_EQ(r.normal, Vec3::UnitZ());
    if (depth < -1e-12) {
      EXPECT_FALSE(r.colliding()) << "trial " << trial << " depth " << depth;
      ++apart;
      continue;
    }
    if (depth < 1e-12) continue;  // touching within rounding: either answer
    ASSERT_TRUE(r.colliding()) << "trial " << trial << " depth " << depth;
    ++colliding;
    // the springs of the corners below the floor: (sum d^{3/2})^{2/3} and its point
    const VertexSpringSum s = vertexSpringSum(b, floor);
    EXPECT_NEAR(s.deepestDepth, depth, 1e-12);
    EXPECT_EQ(r.overlap, s.effectiveDepth);
    EXPECT_GE(r.overlap, depth * (1.0 - 1e-12));  // at least the deepest corner's own spring
    EXPECT_NEAR(r.contactPoint.z(), floor.point.z() - 0.5 * r.overlap, 1e-12);
    EXPECT_NEAR((r.contactPoint - s.loadCentre).head<2>().norm(), 0.0, 1e-12);
  }
  EXPECT_GT(colliding, 100);
  EXPECT_GT(apart, 100);
}

}  // namespace idem::narrowphase
