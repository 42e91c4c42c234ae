// EXACT narrow phase (intersection polyhedron) against analytic volumes and centroids.
#include <gtest/gtest.h>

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

bool finite(const ContactResult& r) {
  return r.normal.allFinite() && std::isfinite(r.overlap) && r.contactPoint.allFinite() &&
         std::isfinite(r.overlapVolume) && std::isfinite(r.contactArea);
}
double overlap1d(double c1, double h1, double c2, double h2) {
  return std::max(0.0, std::min(c1 + h1, c2 + h2) - std::max(c1 - h1, c2 - h2));
}
/// -grad_{c_i} V for two axis-aligned boxes (centres ci, cj, half extents hi, hj):
/// V = prod_k w_k, dw_k/dc_ik = [i's upper end is the lower one] - [i's lower end is the upper
/// one].
Vec3 boxVolumeGradientNormal(const Vec3& ci, const Vec3& hi, const Vec3& cj, const Vec3& hj) {
  Vec3 w, dw;
  for (int k = 0; k < 3; ++k) {
    w[k] = overlap1d(ci[k], hi[k], cj[k], hj[k]);
    dw[k] =
        (ci[k] + hi[k] < cj[k] + hj[k] ? 1.0 : 0.0) - (ci[k] - hi[k] > cj[k] - hj[k] ? 1.0 : 0.0);
  }
  return -Vec3(dw.x() * w.y() * w.z(), dw.y() * w.x() * w.z(), dw.z() * w.x() * w.y());
}

TEST(NarrowPhaseExact, AxisAlignedBoxesOverlapByTheProductOfTheIntervalOverlaps) {
  std::mt19937_64 rng(51);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 ea(uniform(rng, 0.3, 2), uniform(rng, 0.3, 2), uniform(rng, 0.3, 2));
    const Vec3 eb(uniform(rng, 0.3, 2), uniform(rng, 0.3, 2), uniform(rng, 0.3, 2));
    const shape::ConvexPolyhedron a = shape::box(ea.x(), ea.y(), ea.z()),
                                  b = shape::box(eb.x(), eb.y(), eb.z());
    const Vec3 ca(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
    const Vec3 cb(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
    double expected = 1.0;
    Vec3 lo, hi;
    for (int k = 0; k < 3; ++k) {
      expected *= overlap1d(ca[k], 0.5 * ea[k], cb[k], 0.5 * eb[k]);
      lo[k] = std::max(ca[k] - 0.5 * ea[k], cb[k] - 0.5 * eb[k]);
      hi[k] = std::min(ca[k] + 0.5 * ea[k], cb[k] + 0.5 * eb[k]);
    }
    const ContactResult r = exactContact(placed(a, ca), placed(b, cb));
    EXPECT_TRUE(finite(r));
    if (expected <= 0.0) {
      EXPECT_NE(r.status, ContactStatus::Colliding);
      continue;
    }
    EXPECT_EQ(r.status, ContactStatus::Colliding);
    EXPECT_NEAR(r.overlapVolume, expected, 1e-12);
    // the overlap is the box [lo, hi]: its centroid is the contact point
    EXPECT_NEAR((r.contactPoint - 0.5 * (lo + hi)).norm(), 0.0, 1e-11);
    // the normal is -grad V (Feng et al. 2012), the contact area |grad V|
    const Vec3 g = boxVolumeGradientNormal(ca, 0.5 * ea, cb, 0.5 * eb);
    if (g.norm() > 1e-9) {  // (zero when one box is nested in the other: FAST fallback)
      EXPECT_NEAR((r.normal - g.normalized()).norm(), 0.0, 1e-10);
      EXPECT_NEAR(r.contactArea, g.norm(), 1e-11);
    }
  }
}

TEST(NarrowPhaseExact, IdenticalCubesOffsetAlongTheDiagonal) {
  const shape::ConvexPolyhedron cube = shape::box(1.0, 1.0, 1.0);
  std::mt19937_64 rng(52);
  for (double t : {1e-3, 0.1, 0.5, 0.9}) {
    const Quat Q = randomRotation(rng);  // a rigid motion of the whole scene changes nothing
    const Vec3 shift(uniform(rng, -3, 3), uniform(rng, -3, 3), uniform(rng, -3, 3));
    const ContactResult r =
        exactContact(placed(cube, Q * Vec3::Constant(t) + shift, Q), placed(cube, shift, Q));
    ASSERT_EQ(r.status, ContactStatus::Colliding);
    EXPECT_NEAR(r.overlapVolume, std::pow(1.0 - t, 3), 1e-12);
    EXPECT_NEAR((r.normal - Q * Vec3::Constant(1.0 / std::sqrt(3.0))).norm(), 0.0, 1e-10);
    EXPECT_NEAR((r.contactPoint - (Q * Vec3::Constant(0.5 * t) + shift)).norm(), 0.0, 1e-10);
    // the contact surface: three (1-t)^2 squares seen along the diagonal
    EXPECT_NEAR(r.contactArea, 3.0 * std::pow(1.0 - t, 2) / std::sqrt(3.0), 1e-10);
  }
}

TEST(NarrowPhaseExact, RestingCubeContactPointIsTheOverlapCentroidUnderTinyTilts) {
  const shape::ConvexPolyhedron cube = shape::box(1.0, 1.0, 1.0);
  const double s = 1e-3;
  const Body j = placed(cube, Vec3::Zero());
  const ContactResult r0 = exactContact(placed(cube, Vec3(0.3, 0.2, 1.0 - s)), j);
  ASSERT_EQ(r0.status, ContactStatus::Colliding);
  EXPECT_EQ(r0.type, ContactType::FaceFace);
  EXPECT_NEAR(r0.overlapVolume, 0.7 * 0.8 * s, 1e-15);
  // -grad V: mostly +z (0.7 * 0.8), leaning by the side walls (0.8 s along x, 0.7 s along y)
  const Vec3 g(0.8 * s, 0.7 * s, 0.7 * 0.8);
  EXPECT_NEAR(r0.contactArea, g.norm(), 1e-12);
  EXPECT_NEAR((r0.normal - g.normalized()).norm(), 0.0, 1e-12);
  const Vec3 expected(0.15, 0.1, 0.5 - 0.5 * s);
  EXPECT_NEAR((r0.contactPoint - expected).norm(), 0.0, 1e-12);
  std::mt19937_64 rng(53);
  for (double angle : {1e-10, 1e-8, 1e-6}) {
    for (int trial = 0; trial < 10; ++trial) {
      const Quat tilt(
          Eigen::AngleAxisd(angle, Vec3(uniform(rng, -1, 1), uniform(rng, -1, 1), 0).normalized()));
      const ContactResult r = exactContact(placed(cube, Vec3(0.3, 0.2, 1.0 - s), tilt), j);
      ASSERT_EQ(r.status, ContactStatus::Colliding);
      // the overlap centroid moves by ~ angle * L^2 / (12 s) (the wedge of the tilted face)
      EXPECT_NEAR((r.contactPoint - expected).norm(), 0.0, 200.0 * angle + 1e-12) << angle;
    }
  }
}

TEST(NarrowPhaseExact, SweepThroughTouchingStartsAndStopsAtTheExactStep) {
  // as NarrowPhaseFast.Sweep...: faces touch at step 64; Colliding exactly for k > 64 and
  // then with V = 0.7 * 0.8 ... the analytic face overlap times the depth
  const shape::ConvexPolyhedron cube = shape::box(1.0, 1.0, 1.0);
  const Quat turn(Eigen::AngleAxisd(M_PI / 6, Vec3::UnitZ()));
  const Body j = placed(cube, Vec3::Zero());
  constexpr double step = 0x1.0p-10;
  for (int pass = 0; pass < 2; ++pass)
    for (int n = 0; n <= 128; ++n) {
      const int k = pass == 0 ? n : 128 - n;
      const ContactResult r =
          exactContact(placed(cube, Vec3(0.1, 0.05, 1.0 + (64 - k) * step), turn), j);
      EXPECT_EQ(r.status == ContactStatus::Colliding, k > 64) << k;
      EXPECT_TRUE(finite(r));
      if (k <= 64) EXPECT_EQ(r.overlapVolume, 0.0) << k;
    }
}

TEST(NarrowPhaseExact, ThicknessRuleGivesTheGeometricDepth) {
  const shape::ConvexPolyhedron cube = shape::box(1.0, 1.0, 1.0),
                                slab = shape::box(10.0, 10.0, 1.0);
  ExactOptions thickness;
  thickness.depthRule = VolumeToDepth::OverlapThickness;
  std::mt19937_64 rng(54);
  for (int trial = 0; trial < 50; ++trial) {
    const Quat Q = randomRotation(rng);
    const Mat3 R = Q.toRotationMatrix();
    const double reach = 0.5 * (std::abs(R(2, 0)) + std::abs(R(2, 1)) + std::abs(R(2, 2)));
    const double s = uniform(rng, 1e-4, 0.05);
    const ContactResult r = exactContact(placed(cube, Vec3(0.1, -0.2, 0.5 + reach - s), Q),
                                         placed(slab, Vec3::Zero()), thickness);
    ASSERT_EQ(r.status, ContactStatus::Colliding);
    EXPECT_NEAR(r.overlap, s, 1e-12);
    EXPECT_NEAR(r.normal.z(), 1.0, 1e-12);  // the slab's faces inside the cube: its top face only
  }
}

TEST(NarrowPhaseExact, LensDepthInvertsTheSphereLensVolume) {
  // the lens volume itself against the cap formula: V = pi h^2 (3r - h) / 3 per cap
  const double ri = 1.0, rj = 0.5, d = 1.2, depth = ri + rj - d;
  const double hi = (rj - ri + d) * (rj + ri - d) / (2 * d),
               hj = (ri - rj + d) * (ri + rj - d) / (2 * d);
  const double caps = M_PI * hi * hi * (3 * ri - hi) / 3 + M_PI * hj * hj * (3 * rj - hj) / 3;
  EXPECT_NEAR(lensVolume(depth, ri, rj), caps, 1e-14);
  EXPECT_NEAR(lensVolume(0.1, 1.0, INFINITY), M_PI * 0.01 * (3.0 - 0.1) / 3.0, 1e-15);
  for (double s : {1e-9, 1e-4, 0.05, 0.3, 0.9}) {
    EXPECT_NEAR(lensDepthFromVolume(lensVolume(s, ri, rj), ri, rj), s, 1e-12 * (1 + s) + 1e-9 * s);
    EXPECT_NEAR(lensDepthFromVolume(lensVolume(s, ri, INFINITY), ri, INFINITY), s, 1e-12);
  }
  EXPECT_EQ(lensDepthFromVolume(0.0, ri, rj), 0.0);
  EXPECT_EQ(lensDepthFromVolume(100.0, ri, rj), 2 * rj);
}

TEST(NarrowPhaseExact, TinyOverlapsAndExactTouchingAreWellDefined) {
  const shape::ConvexPolyhedron cube = shape::box(1.0, 1.0, 1.0);
  const Body j = placed(cube, Vec3::Zero());
  ExactOptions thickness;
  thickness.depthRule = VolumeToDepth::OverlapThickness;
  const shape::ConvexPolyhedron small = shape::box(0.8, 0.8, 0.8);
  for (double s : {1e-12, 1e-10, 1e-8}) {  // a smaller cube centred on the top face: normal +z
    const ContactResult r = exactContact(placed(small, Vec3(0.02, 0.01, 0.9 - s)), j, thickness);
    EXPECT_EQ(r.status, ContactStatus::Colliding) << s;
    EXPECT_NEAR(r.overlapVolume, 0.64 * s, 1e-3 * s) << s;
    EXPECT_NEAR(r.normal.z(), 1.0, 1e-12) << s;
    EXPECT_NEAR(r.overlap, s, 1e-3 * s) << s;
    EXPECT_TRUE(finite(r));
  }
  const Quat Q = Quat::FromTwoVectors(Vec3(1, 1, 1).normalized(), -Vec3::UnitZ());
  const Mat3 R = Q.toRotationMatrix();
  const double reach = 0.5 * (std::abs(R(2, 0)) + std::abs(R(2, 1)) + std::abs(R(2, 2)));
  for (double s :
       {1e-12, 1e-9}) {  // a corner: V = s^3 * sqrt(3) / 2 (corner tetrahedron cut at depth s)
    const ContactResult r =
        exactContact(placed(cube, Vec3(0.0, 0.0, 0.5 + reach - s), Q), j, thickness);
    EXPECT_EQ(r.status, ContactStatus::Colliding) << s;
    EXPECT_NEAR(r.overlap, s, 1e-2 * s) << s;
    EXPECT_NEAR(r.overlapVolume, std::sqrt(3.0) / 2.0 * s * s * s, 0.05 * s * s * s) << s;
    EXPECT_EQ(r.type, ContactType::VertexFace);
    EXPECT_TRUE(finite(r));
  }
  // exactly touching: no volume; Touching or Separated (zero-volume intersection), never NaN
  for (const Vec3& at : {Vec3(0, 0, 1), Vec3(1, 1, 1), Vec3(1, 0.3, 0)}) {
    const ContactResult r = exactContact(placed(cube, at), j);
    EXPECT_NE(r.status, ContactStatus::Colliding);
    EXPECT_NEAR(r.overlapVolume, 0.0, 1e-14);
    EXPECT_TRUE(finite(r));
  }
}

TEST(NarrowPhaseExact, OneBodyInsideTheOtherFallsBackToTheFastNormal) {
  const shape::ConvexPolyhedron big = shape::box(4.0, 4.0, 4.0), small = shape::box(1.0, 1.0, 1.0);
  const ContactResult r =
      exactContact(placed(small, Vec3(0.2, 0.0, 0.0)), placed(big, Vec3::Zero()));
  ASSERT_EQ(r.status, ContactStatus::Colliding);
  EXPECT_NEAR(r.overlapVolume, 1.0, 1e-12);
  EXPECT_NEAR(r.normal.x(), 1.0, 1e-12);  // shortest way out: +x (1.8 + 0.5 vs 2.5 elsewhere)
  EXPECT_TRUE(finite(r));
}

}  // namespace
}  // namespace idem::narrowphase
