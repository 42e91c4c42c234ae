// Cross-checks: quasi-spheres against the sphere answer, FAST against EXACT, i <-> j symmetry,
// the paper's aspect ratios, and the bridge to the contact law.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "idem/narrowphase/narrowphase.h"
#include "idem/shape/generators.h"
#include "placement.h"

namespace idem::narrowphase {
namespace {

using testing::placed;
using testing::randomRotation;
using testing::uniform;

Vec3 randomUnit(std::mt19937_64& rng) {
  for (;;) {
    const Vec3 v(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
    if (v.squaredNorm() > 1e-3 && v.squaredNorm() <= 1.0) return v.normalized();
  }
}
bool finite(const ContactResult& r) {
  return r.normal.allFinite() && std::isfinite(r.overlap) && r.contactPoint.allFinite() &&
         r.witnessI.allFinite() && r.witnessJ.allFinite() && std::isfinite(r.overlapVolume);
}
double angleBetween(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

/// Fibonacci lattice on the unit sphere: the hull is inscribed in the unit sphere.
shape::ConvexPolyhedron fibonacciSphere(int n) {
  std::vector<shape::Vec3> p;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < n; ++k) {
    const double z = 1.0 - (2.0 * k + 1.0) / n, r = std::sqrt(1.0 - z * z);
    p.emplace_back(r * std::cos(golden * k), r * std::sin(golden * k), z);
  }
  return shape::ConvexPolyhedron::fromPoints(p);
}
/// Radius of the largest origin-centred ball inside (input frame): min over face planes.
double inscribedRadius(const shape::ConvexPolyhedron& s) {
  double r = INFINITY;
  for (std::size_t f = 0; f < s.faces().size(); ++f) {
    const Vec3 n = s.rotation().transpose() * s.faceNormals()[f];
    const Vec3 x = s.rotation().transpose() * s.vertices()[s.faces()[f][0]] + s.inputCentroid();
    r = std::min(r, n.dot(x));
  }
  return r;
}

TEST(NarrowPhaseConsistency, QuasiSpheresApproachTheSphereAnswer) {
  // B(r_in) in P in B(1) and penetration depth grows with inclusion, so the sphere answers
  // bracket it: 2 r_in - d <= s_n <= 2 - d; likewise for the lens volumes (EXACT).
  std::mt19937_64 rng(61);
  double previousError = INFINITY;
  for (int n : {40, 160, 640, 2560}) {
    const shape::ConvexPolyhedron s = fibonacciSphere(n);
    const double rin = inscribedRadius(s);
    double worstDepth = 0.0, worstAngle = 0.0;
    for (int trial = 0; trial < 10; ++trial) {
      const double d = 2.0 * rin - uniform(rng, 0.02, 0.2);
      const Vec3 u = randomUnit(rng);
      const Body i = placed(s, d * u, randomRotation(rng)),
                 j = placed(s, Vec3::Zero(), randomRotation(rng));
      SeparationCache cache;
      const ContactResult f = fastContact(i, j, cache);
      ASSERT_EQ(f.status, ContactStatus::Colliding);
      EXPECT_GE(f.overlap, 2 * rin - d - 1e-12);
      EXPECT_LE(f.overlap, 2.0 - d + 1e-12);
      const ContactResult e = exactContact(i, j);
      ASSERT_EQ(e.status, ContactStatus::Colliding);
      EXPECT_GE(e.overlapVolume, lensVolume(2 * rin - d, rin, rin) - 1e-12);
      EXPECT_LE(e.overlapVolume, lensVolume(2.0 - d, 1.0, 1.0) + 1e-12);
      worstDepth = std::max(worstDepth, std::abs(f.overlap - (2.0 - d)));
      worstAngle = std::max({worstAngle, angleBetween(f.normal, u), angleBetween(e.normal, u)});
      EXPECT_TRUE(finite(f) && finite(e));
    }
    // the error is bounded by the facet sagitta 1 - r_in, which shrinks like 1/n
    EXPECT_LE(worstDepth, 2.0 * (1.0 - rin) + 1e-12) << n;
    EXPECT_LT(worstDepth, previousError) << n;
    previousError = 2.0 * (1.0 - rin);
    if (n == 2560) {
      EXPECT_LT(worstDepth, 3e-3);
      EXPECT_LT(worstAngle, 0.1);  // rad; the facets of the contact patch tilt the normal
    }
  }
}

TEST(NarrowPhaseConsistency, FastAndExactAgreeOnRandomPairs) {
  // Same status away from touching; for shallow overlaps (s_n < 2 % of the size) the EXACT
  // normal (area-weighted) stays within 35 degrees of the penetration normal, and within 10
  // degrees on average. (They differ by definition: for an edge crossing an edge EPA gives
  // the common perpendicular, the overlap gives the mean normal of the faces involved.)
  std::mt19937_64 rng(62);
  std::vector<shape::ConvexPolyhedron> shapes;
  for (int k = 0; k < 6; ++k)
    shapes.push_back(shape::randomSpheroidPolyhedron(25, 0.5 + 0.3 * k, 100 + k));
  int compared = 0, shallow = 0;
  double worstAngle = 0.0, sumAngle = 0.0;
  for (int trial = 0; trial < 1500; ++trial) {
    const shape::ConvexPolyhedron& a = shapes[rng() % shapes.size()];
    const shape::ConvexPolyhedron& b = shapes[rng() % shapes.size()];
    const double d = uniform(rng, 0.3, 1.1) * (a.boundingRadius() + b.boundingRadius());
    const Body i = placed(a, d * randomUnit(rng), randomRotation(rng)),
               j = placed(b, Vec3::Zero(), randomRotation(rng));
    SeparationCache cache;
    const ContactResult f = fastContact(i, j, cache);
    const ContactResult e = exactContact(i, j);
    ASSERT_TRUE(finite(f) && finite(e)) << trial;
    ASSERT_NE(f.status, ContactStatus::Indeterminate) << trial;
    if (std::abs(f.overlap) < 1e-9) continue;
    ++compared;
    EXPECT_EQ(f.status == ContactStatus::Colliding, e.status == ContactStatus::Colliding)
        << trial << " " << f.overlap;
    if (f.status == ContactStatus::Colliding && f.overlap < 0.02 * pairScale(i, j)) {
      ++shallow;
      const double angle = angleBetween(f.normal, e.normal);
      worstAngle = std::max(worstAngle, angle);
      sumAngle += angle;
    }
  }
  EXPECT_GT(compared, 1000);
  ASSERT_GT(shallow, 20);
  EXPECT_LT(worstAngle, 35.0 * M_PI / 180.0);
  EXPECT_LT(sumAngle / shallow, 10.0 * M_PI / 180.0);
}

TEST(NarrowPhaseConsistency, SwappingBodiesFlipsTheNormalAndKeepsTheDepth) {
  std::mt19937_64 rng(63);
  const shape::ConvexPolyhedron a = shape::randomSpheroidPolyhedron(25, 0.5, 7);
  const shape::ConvexPolyhedron b = shape::randomSpheroidPolyhedron(25, 2.0, 8);
  int colliding = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const double d = uniform(rng, 0.3, 0.8) * (a.boundingRadius() + b.boundingRadius());
    const Body i = placed(a, d * randomUnit(rng) + Vec3(3, -2, 1), randomRotation(rng));
    const Body j = placed(b, Vec3(3, -2, 1), randomRotation(rng));
    SeparationCache c1, c2;
    const ContactResult fij = fastContact(i, j, c1), fji = fastContact(j, i, c2);
    EXPECT_EQ(fij.status, fji.status);
    if (fij.status != ContactStatus::Colliding) continue;
    ++colliding;
    EXPECT_NEAR(fij.overlap, fji.overlap, 1e-12);
    EXPECT_NEAR((fij.normal + fji.normal).norm(), 0.0, 1e-9);
    EXPECT_NEAR((fij.contactPoint - fji.contactPoint).norm(), 0.0, 1e-9);
    EXPECT_EQ(fij.type, fji.type) << contactTypeName(fij.type) << " vs "
                                  << contactTypeName(fji.type) << " s " << fij.overlap;
    const ContactResult eij = exactContact(i, j), eji = exactContact(j, i);
    ASSERT_EQ(eij.status, eji.status);
    EXPECT_NEAR(eij.overlapVolume, eji.overlapVolume, 1e-12);
    EXPECT_NEAR(eij.overlap, eji.overlap, 1e-10);
    EXPECT_NEAR((eij.normal + eji.normal).norm(), 0.0, 1e-9);
    EXPECT_NEAR((eij.contactPoint - eji.contactPoint).norm(), 0.0, 1e-10);
  }
  EXPECT_GT(colliding, 100);
}

TEST(NarrowPhaseConsistency, PaperAspectRatiosAndTinyOverlapsStayFinite) {
  // AR 0.5 and 2.0 (Table 2), from deep to 1e-12 of the size along the FAST normal.
  std::mt19937_64 rng(64);
  const shape::ConvexPolyhedron oblate =
      shape::randomSpheroidPolyhedron(25, 0.5, 11).scaledToEquivalentDiameter(1e-3);
  const shape::ConvexPolyhedron prolate =
      shape::randomSpheroidPolyhedron(25, 2.0, 12).scaledToEquivalentDiameter(1e-3);
  for (int trial = 0; trial < 100; ++trial) {
    const Quat qi = randomRotation(rng), qj = randomRotation(rng);
    const Vec3 u = randomUnit(rng);
    const Vec3 origin(0.02, 0.01, 0.03);  // a LIGGGHTS-like domain position [m]
    // find the touching distance along u by bisection on the FAST status (independent of
    // the depth value), then push in by 1e-12 of the size
    double lo = 0.0, hi = 2e-3;
    for (int it = 0; it < 80; ++it) {
      const double mid = 0.5 * (lo + hi);
      SeparationCache c;
      const ContactResult r =
          fastContact(Body{&oblate, {origin + mid * u, qi}}, Body{&prolate, {origin, qj}}, c);
      (r.status == ContactStatus::Separated ? hi : lo) = mid;
    }
    for (double push : {1e-12, 1e-9, 1e-6, 1e-4}) {
      const Body i{&oblate, {origin + (lo - push * 1e-3) * u, qi}}, j{&prolate, {origin, qj}};
      SeparationCache c;
      const ContactResult f = fastContact(i, j, c);
      const ContactResult e = exactContact(i, j);
      ASSERT_TRUE(finite(f) && finite(e)) << push;
      {
        EXPECT_EQ(f.status, ContactStatus::Colliding) << push;
        EXPECT_GT(f.overlap, 0.0);
        EXPECT_LE(f.overlap, push * 1e-3 * 1.000001 + 1e-17);  // the pair separates by moving back
      }
      EXPECT_EQ(e.status, ContactStatus::Colliding) << push;
    }
  }
}

/// Projection overlap along u by brute force over the vertices: h_j(u) + h_i(-u).
double projectionOverlap(const Body& i, const Body& j, const Vec3& u) {
  double maxJ = -INFINITY, minI = INFINITY;
  const Mat3 Ri = i.pose.orientation.toRotationMatrix(), Rj = j.pose.orientation.toRotationMatrix();
  for (const Vec3& v : j.shape->vertices()) maxJ = std::max(maxJ, u.dot(Rj * v + j.pose.position));
  for (const Vec3& v : i.shape->vertices()) minI = std::min(minI, u.dot(Ri * v + i.pose.position));
  return maxJ - minI;
}

TEST(NarrowPhaseConsistency, PenetrationVectorSeparatesAndIsMinimal) {
  // Independent of EPA: the penetration depth of convex bodies is min_u (h_j(u) + h_i(-u)),
  // so (a) s_n equals the brute-force projection overlap along the reported normal, (b) no
  // sampled direction has a smaller overlap, (c) moving i by (s_n + eps) n separates.
  // Shapes from 4 to 200 corners, AR 0.2 to 5, deep and shallow overlaps.
  std::mt19937_64 rng(65);
  std::vector<shape::ConvexPolyhedron> shapes;
  const int corners[] = {4, 8, 25, 60, 200};
  const double ratios[] = {0.2, 0.5, 1.0, 2.0, 5.0};
  for (int k = 0; k < 5; ++k)
    shapes.push_back(shape::randomSpheroidPolyhedron(corners[k], ratios[(k + 2) % 5], 200 + k));
  std::vector<Vec3> directions;
  for (int k = 0; k < 2000; ++k) directions.push_back(randomUnit(rng));
  int colliding = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const shape::ConvexPolyhedron& a = shapes[rng() % shapes.size()];
    const shape::ConvexPolyhedron& b = shapes[rng() % shapes.size()];
    const double d = uniform(rng, 0.05, 1.0) * (a.boundingRadius() + b.boundingRadius());
    const Body i{&a, {d * randomUnit(rng), randomRotation(rng)}},
        j{&b, {Vec3::Zero(), randomRotation(rng)}};
    SeparationCache cache;
    const ContactResult f = fastContact(i, j, cache);
    ASSERT_TRUE(finite(f));
    ASSERT_NE(f.status, ContactStatus::Indeterminate) << trial;
    if (f.status != ContactStatus::Colliding) continue;
    ++colliding;
    EXPECT_NEAR(f.overlap, projectionOverlap(i, j, f.normal), 1e-12) << trial;
    double best = INFINITY;
    for (const Vec3& u : directions) best = std::min(best, projectionOverlap(i, j, u));
    EXPECT_LE(f.overlap, best + 1e-12) << trial;
    Body moved = i;
    moved.pose.position += (f.overlap + 1e-9) * f.normal;
    SeparationCache c2;
    EXPECT_EQ(fastContact(moved, j, c2).status, ContactStatus::Separated) << trial;
    const ContactResult e = exactContact(i, j);
    ASSERT_TRUE(finite(e));
    EXPECT_EQ(e.status, ContactStatus::Colliding) << trial;
    EXPECT_GT(e.overlapVolume, 0.0);
    EXPECT_LE(e.overlapVolume, std::min(a.volume(), b.volume()) * (1 + 1e-12));
  }
  EXPECT_GT(colliding, 150);
}

// A unit cube on a slab tilting from 0 to 0.02 rad in 400 steps about y (through the face-face /
// edge-face switch at featureAngle = 1e-3), its low face always s = 1e-3 deep: the largest move
// of the FAST contact point between two steps, and its final position.
struct RockingPath {
  double worstJump = 0.0;
  Vec3 final = Vec3::Constant(NAN);
  bool allColliding = true;
};
constexpr double kRockDepth = 1e-3, kRockAngle = 0.02;
constexpr int kRockSteps = 400;
/// `exact`: exactContact instead (the overlap volume's centroid); `axis`, `steps`: the tilt's
/// axis and the number of steps to kRockAngle.
RockingPath rockCube(const FastOptions& options, bool exact = false,
                     const Vec3& axis = Vec3::UnitY(), int steps = kRockSteps) {
  const shape::ConvexPolyhedron cube = shape::box(1.0, 1.0, 1.0),
                                slab = shape::box(10.0, 10.0, 1.0);
  const Body j{&slab, {Vec3::Zero(), Quat::Identity()}};
  RockingPath path;
  for (int k = 0; k <= steps; ++k) {
    const Quat Q(Eigen::AngleAxisd(kRockAngle * k / steps, axis.normalized()));
    const Mat3 R = Q.toRotationMatrix();
    const double reach = 0.5 * (std::abs(R(2, 0)) + std::abs(R(2, 1)) + std::abs(R(2, 2)));
    SeparationCache cache;
    const Body i{&cube, {Vec3(0, 0, 0.5 + reach - kRockDepth), Q}};
    const ContactResult r = exact ? exactContact(i, j) : fastContact(i, j, cache, options);
    path.allColliding = path.allColliding && r.status == ContactStatus::Colliding;
    if (k > 0) path.worstJump = std::max(path.worstJump, (r.contactPoint - path.final).norm());
    path.final = r.contactPoint;
  }
  return path;
}

TEST(NarrowPhaseConsistency, ContactPointMovesContinuouslyWhileACubeRocks) {
  // The section's area centroid (the default) never jumps (no chatter between corners).
  const RockingPath path = rockCube(FastOptions{});
  ASSERT_TRUE(path.allColliding);
  const double s = kRockDepth;
  // Analytic path: while the whole face is below the slab top (theta < s/L) the section is the
  // face (point at x = 0); beyond, a strip of width w = s/theta at the low edge (x = L/2 - w/2).
  // Its fastest motion is dx/dtheta = s/(2 theta^2) = L^2/(2 s) at theta = s/L: continuous,
  // bounded by that slope times the step.
  const double dTheta = kRockAngle / kRockSteps;
  EXPECT_LT(path.worstJump, 1.05 * dTheta / (2.0 * s) + 1e-9);
  // final: low edge at x = (cos t - sin t) / 2, depth s; the section runs from where the
  // side face crosses the slab top (s tan t beyond the edge) to where the bottom face does
  // (s / tan t before it)
  const double t = kRockAngle, edge = 0.5 * (std::cos(t) - std::sin(t));
  EXPECT_NEAR(path.final.x(), edge + 0.5 * (s * std::tan(t) - s / std::tan(t)), 1e-9);
  EXPECT_NEAR(path.final.y(), 0.0, 1e-12);
}

TEST(NarrowPhaseConsistency, ContactPointMovesContinuouslyWhileACubeRocksDepthWeighted) {
  FastOptions depthWeighted;
  depthWeighted.facePoint = FacePoint::DepthWeighted;
  const RockingPath path = rockCube(depthWeighted);
  ASSERT_TRUE(path.allColliding);
  const double s = kRockDepth;
  // Analytic path (the point is the depth-weighted centroid of the overlap, contact_patch.h):
  // while the whole face is below the slab top (theta < s/L), x = L^2 theta / (12 d_c) with the
  // depth d_c = s - L theta / 2 at the face's centre; beyond, the overlap is a wedge from depth s
  // at the low edge to 0 a width w = s/theta inside, x = L/2 - w/3. Both branches meet with the
  // same slope dx/dtheta = L^2/(3 s) at theta = s/L, the fastest motion: continuous, bounded by
  // that slope times the step (below the L^2/(2 s) of the section's area centroid).
  const double dTheta = kRockAngle / kRockSteps;
  EXPECT_LT(path.worstJump, 1.05 * dTheta / (3.0 * s) + 1e-9);
  // final: low edge at x = (cos t - sin t) / 2, depth s; the overlap's section by the x-z plane
  // is the triangle from where the side face crosses the slab top (s tan t beyond the edge)
  // through the edge (depth s) to where the bottom face does (s / tan t before it): its
  // centroid is the mean of the three
  const double t = kRockAngle, edge = 0.5 * (std::cos(t) - std::sin(t));
  EXPECT_NEAR(path.final.x(), edge + (s * std::tan(t) - s / std::tan(t)) / 3.0, 1e-9);
  EXPECT_NEAR(path.final.y(), 0.0, 1e-12);
}

TEST(NarrowPhaseConsistency, ExactContactPointMovesContinuouslyWhileACubeRocks) {
  // The EXACT method's point (the overlap volume's centroid) and depth are integrals over the
  // overlap: continuous in the poses whatever the features, about y (face-face, then edge-face)
  // and about (1, 2, 0), where the FAST features turn vertex-face at the feature angle while all
  // four bottom corners still penetrate (the second deepest leaves at theta = 2.2e-3) and FAST's
  // point jumps to the deepest corner. The largest move per step stays below the FAST
  // depth-weighted bound L^2 / (3 s) per radian times sqrt 2 and halves when the step does (a
  // jump would not).
  const double s = kRockDepth, L = 1.0, dTheta = kRockAngle / kRockSteps;
  for (const Vec3& axis : {Vec3(0.0, 1.0, 0.0), Vec3(1.0, 2.0, 0.0)}) {
    const RockingPath path = rockCube({}, true, axis), fine = rockCube({}, true, axis, 2 * kRockSteps);
    ASSERT_TRUE(path.allColliding && fine.allColliding);
    EXPECT_LT(path.worstJump, std::sqrt(2.0) * L * L / (3.0 * s) * dTheta) << axis.transpose();
    EXPECT_LT(fine.worstJump, 0.6 * path.worstJump) << axis.transpose();
  }
}

TEST(NarrowPhaseConsistency, MakeContactFillsKinematicsAndLeverArms) {
  const shape::ConvexPolyhedron cube = shape::box(1.0, 1.0, 1.0);
  const double s = 1e-3;
  const Body i = placed(cube, Vec3(0.3, 0.2, 1.0 - s)), j = placed(cube, Vec3::Zero());
  SeparationCache cache;
  const ContactResult r = fastContact(i, j, cache);
  contact::BodyState si, sj;
  si.position = i.pose.position, sj.position = j.pose.position;
  si.velocity = Vec3(0.1, 0, -1), sj.velocity = Vec3(0, 0.2, 0.5);
  si.angularVelocity = Vec3(0, 0, 2), sj.angularVelocity = Vec3(1, 0, 0);
  si.mass = 2.0, sj.mass = 3.0;
  const std::optional<contact::Contact> c = makeContact(r, si, 1.2, sj, 0.8);
  ASSERT_TRUE(c.has_value());
  const Vec3 point(0.15, 0.1, 0.5 - 0.5 * s);  // centroid of the overlap square
  EXPECT_NEAR((c->leverI - (point - si.position)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((c->leverJ - (point - sj.position)).norm(), 0.0, 1e-12);
  const Vec3 vi = si.velocity + si.angularVelocity.cross(point - si.position);
  const Vec3 vj = sj.velocity + sj.angularVelocity.cross(point - sj.position);
  EXPECT_NEAR((c->kinematics.relativeVelocity - (vi - vj)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(c->kinematics.equivalentRadius, 1.2 * 0.8 / (2 * 2.0), 1e-15);  // eq. 10
  EXPECT_NEAR(c->kinematics.effectiveMass, 6.0 / 5.0, 1e-15);                 // eq. 9
  EXPECT_NEAR(c->kinematics.overlap, s, 1e-13);
  EXPECT_NEAR(c->kinematics.normal.z(), 1.0, 1e-12);
  // separated: nothing
  SeparationCache c2;
  EXPECT_FALSE(
      makeContact(fastContact(placed(cube, Vec3(0, 0, 1.5)), j, c2), si, 1.2, sj, 0.8).has_value());
  // a wall: R* = L_i / 2, m* = m_i, lever on the wall zero
  const ContactResult w = planeContact(placed(cube, Vec3(0, 0, 0.5 - s)), PlaneWall{});
  const std::optional<contact::Contact> cw = makeWallContact(w, si, 1.2, Vec3::Zero());
  ASSERT_TRUE(cw.has_value());
  EXPECT_NEAR(cw->kinematics.equivalentRadius, 0.6, 1e-15);
  EXPECT_NEAR(cw->kinematics.effectiveMass, 2.0, 1e-15);
  EXPECT_EQ(cw->leverJ, Vec3::Zero());
}

TEST(NarrowPhaseConsistency, MethodIsSelectedAtRunTime) {
  const shape::ConvexPolyhedron cube = shape::box(1.0, 1.0, 1.0);
  const Body i = placed(cube, Vec3(0.3, 0.2, 0.9)), j = placed(cube, Vec3::Zero());
  NarrowPhaseOptions opt;
  SeparationCache cache;
  opt.method = methodFromName("fast");
  EXPECT_EQ(collide(i, j, opt, cache).overlapVolume, 0.0);
  opt.method = methodFromName("exact");
  EXPECT_NEAR(collide(i, j, opt, cache).overlapVolume, 0.7 * 0.8 * 0.1, 1e-12);
  EXPECT_THROW(methodFromName("sat"), std::invalid_argument);
}

}  // namespace
}  // namespace idem::narrowphase
