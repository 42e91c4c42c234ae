// FAST narrow phase (GJK + EPA + clipped manifold) against analytic box answers.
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



ContactResult fast(const Body& i, const Body& j, FacePoint facePoint = FacePoint::SectionCentroid) {
  SeparationCache cache;
  FastOptions options;
  options.facePoint = facePoint;
  return fastContact(i, j, cache, options);
}

bool finite(const ContactResult& r) {
  return r.normal.allFinite() && std::isfinite(r.overlap) && r.contactPoint.allFinite() &&
         r.witnessI.allFinite() && r.witnessJ.allFinite();
}

TEST(NarrowPhaseFast, BoxesAlongFaceNormalsGiveTheAnalyticDepth) {
  const shape::ConvexPolyhedron a = shape::box(1.0, 2.0, 3.0), b = shape::box(0.5, 1.5, 0.7);
  const Vec3 ha(0.5, 1.0, 1.5), hb(0.25, 0.75, 0.35);
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {1.0, -1.0})
      for (double depth : {1e-6, 1e-3, 0.1}) {
        Vec3 c = Vec3(0.05, -0.1, 0.07);  // small lateral offset
        c[axis] = sign * (ha[axis] + hb[axis] - depth);
        const ContactResult r = fast(placed(a, c), placed(b, Vec3::Zero()));
        ASSERT_EQ(r.status, ContactStatus::Colliding);
        EXPECT_NEAR(r.overlap, depth, 1e-13);
        EXPECT_NEAR(r.normal[axis], sign, 1e-12);
        EXPECT_EQ(r.type, ContactType::FaceFace);
        EXPECT_NEAR((r.witnessJ - r.witnessI - r.overlap * r.normal).norm(), 0.0, 1e-12);
      }
}

TEST(NarrowPhaseFast, RandomlyRotatedPairKeepsTheAnalyticDepth) {
  // A rigid motion of the whole scene changes nothing: depth as along the axes, normal rotated.
  std::mt19937_64 rng(41);
  const shape::ConvexPolyhedron a = shape::box(1.0, 1.0, 1.0), b = shape::box(2.0, 1.0, 0.5);
  for (int trial = 0; trial < 100; ++trial) {
    const Quat Q = randomRotation(rng);
    const Vec3 t(uniform(rng, -5, 5), uniform(rng, -5, 5), uniform(rng, -5, 5));
    const double depth = uniform(rng, 1e-4, 0.2);
    const Vec3 c(uniform(rng, -0.3, 0.3), uniform(rng, -0.2, 0.2), 0.5 + 0.25 - depth);
    const ContactResult r = fast(placed(a, Q * c + t, Q), placed(b, t, Q));
    ASSERT_EQ(r.status, ContactStatus::Colliding);
    EXPECT_NEAR(r.overlap, depth, 1e-12);
    EXPECT_NEAR((r.normal - Q * Vec3::UnitZ()).norm(), 0.0, 1e-10);
  }
}

TEST(NarrowPhaseFast, RotatedCubeOnSlabPenetratesByItsLowestCorner) {
  // Slab much wider than the cube: the minimum translation is vertical, s_n = top - min z,
  // min z of a cube of half side h rotated by R = c_z - h sum_k |R_zk|.
  std::mt19937_64 rng(42);
  const shape::ConvexPolyhedron cube = shape::box(1.0, 1.0, 1.0),
                                slab = shape::box(20.0, 20.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Quat Q = randomRotation(rng);
    const Mat3 R = Q.toRotationMatrix();
    const double reach = 0.5 * (std::abs(R(2, 0)) + std::abs(R(2, 1)) + std::abs(R(2, 2)));
    const double depth = uniform(rng, 1e-5, 0.05);
    const Vec3 c(uniform(rng, -1, 1), uniform(rng, -1, 1), 0.5 + reach - depth);
    const ContactResult r = fast(placed(cube, c, Q), placed(slab, Vec3::Zero()));
    ASSERT_EQ(r.status, ContactStatus::Colliding);
    EXPECT_NEAR(r.overlap, depth, 1e-12);
    EXPECT_NEAR(r.normal.z(), 1.0, 1e-12);
    EXPECT_NEAR(r.contactPoint.z(), 0.5 - 0.5 * depth, 1e-9);
  }
}

TEST(NarrowPhaseFast, SweepThroughTouchingStartsAndStopsAtTheExactStep) {
  // Cube i (turned 30 degrees about z) descends onto cube j in steps of 2^-10 (exact in
  // binary); the faces touch at step 64. Then it rises again through the same positions.
  const shape::ConvexPolyhedron cube = shape::box(1.0, 1.0, 1.0);
  const Quat turn(Eigen::AngleAxisd(M_PI / 6, Vec3::UnitZ()));
  const Body j = placed(cube, Vec3::Zero());
  constexpr double step = 0x1.0p-10;
  SeparationCache cache;
  auto statusAt = [&](int k) {
    const Body i = placed(cube, Vec3(0.1, 0.05, 1.0 + (64 - k) * step), turn);
    return fastContact(i, j, cache).status;
  };
  for (int k = 0; k <= 128; ++k) {
    const ContactStatus s = statusAt(k);
    const ContactStatus expected = k < 64    ? ContactStatus::Separated
                                   : k == 64 ? ContactStatus::Touching
                                             : ContactStatus::Colliding;
    EXPECT_EQ(s, expected) << "descending, step " << k;
  }
  for (int k = 128; k >= 0; --k) {
    const ContactStatus s = statusAt(k);
    const ContactStatus expected = k < 64    ? ContactStatus::Separated
                                   : k == 64 ? ContactStatus::Touching
                                             : ContactStatus::Colliding;
    EXPECT_EQ(s, expected) << "rising, step " << k;
  }
}

TEST(NarrowPhaseFast, GapOfSeparatedBoxesIsTheAnalyticDistance) {
  const shape::ConvexPolyhedron cube = shape::box(1.0, 1.0, 1.0);
  // corner-to-corner across a diagonal gap g: distance g * sqrt(3)
  const double g = 0.25;
  SeparationCache cache;
  FastOptions noEarlyOut;
  noEarlyOut.separatedEarlyOut = false;
  const ContactResult r = fastContact(placed(cube, Vec3::Constant(1.0 + g)),
                                      placed(cube, Vec3::Zero()), cache, noEarlyOut);
  EXPECT_EQ(r.status, ContactStatus::Separated);
  EXPECT_NEAR(r.overlap, -g * std::sqrt(3.0), 1e-12);
  EXPECT_NEAR((r.normal - Vec3::Constant(1.0 / std::sqrt(3.0))).norm(), 0.0, 1e-10);
  EXPECT_NEAR((r.witnessI - Vec3::Constant(0.5 + g)).norm(), 0.0, 1e-10);
}

TEST(NarrowPhaseFast, RestingCubeContactPointIsTheCentroidOfTheOverlapSquare) {
  // Cube i on cube j, offset (0.3, 0.2), overlap 1e-3: the faces overlap on
  // [-0.2, 0.5] x [-0.3, 0.5], centroid (0.15, 0.1), mid-plane z = 0.5 - overlap / 2.
  const shape::ConvexPolyhedron cube = shape::box(1.0, 1.0, 1.0);
  const double s = 1e-3;
  const Vec3 expected(0.15, 0.1, 0.5 - 0.5 * s);
  const Body j = placed(cube, Vec3::Zero());
  // parallel faces: both rules give the centroid of the overlap square
  for (FacePoint rule : {FacePoint::SectionCentroid, FacePoint::DepthWeighted}) {
    const ContactResult r0 = fast(placed(cube, Vec3(0.3, 0.2, 1.0 - s)), j, rule);
    ASSERT_EQ(r0.status, ContactStatus::Colliding);
    EXPECT_EQ(r0.type, ContactType::FaceFace);
    EXPECT_NEAR((r0.contactPoint - expected).norm(), 0.0, 1e-12);
    EXPECT_NEAR(r0.contactArea, 0.7 * 0.8, 1e-12);
  }
  // tiny tilts (the section's area centroid): the point moves by O(angle), never jumps to a corner
  std::mt19937_64 rng(43);
  for (double angle : {1e-10, 1e-8, 1e-6, 1e-5}) {
    for (int trial = 0; trial < 20; ++trial) {
      const Vec3 axis = Vec3(uniform(rng, -1, 1), uniform(rng, -1, 1), 0.0).normalized();
      const Quat tilt(Eigen::AngleAxisd(angle, axis));
      const ContactResult r = fast(placed(cube, Vec3(0.3, 0.2, 1.0 - s), tilt), j);
      ASSERT_EQ(r.status, ContactStatus::Colliding);
      EXPECT_EQ(r.type, ContactType::FaceFace);
      EXPECT_NEAR((r.contactPoint - expected).norm(), 0.0, 10.0 * angle + 1e-12) << angle;
    }
  }
}

TEST(NarrowPhaseFast, RestingCubeContactPointIsTheCentroidOfTheOverlapSquareDepthWeighted) {
  // The scene of the test above (its untilted cube gives the square's centroid with either
  // rule), with the depth-weighted rule.
  const shape::ConvexPolyhedron cube = shape::box(1.0, 1.0, 1.0);
  const double s = 1e-3;
  const Vec3 expected(0.15, 0.1, 0.5 - 0.5 * s);
  const Body j = placed(cube, Vec3::Zero());
  // tiny tilts: the point moves continuously, never jumps to a corner. It is the centroid of
  // the overlap weighted by the depth d(x) = d_c + g . (x - c), linear over the square (the
  // resultant of a pressure proportional to the depth): c + J g / (A d_c), J the square's
  // second moment of area, g the depth's gradient from the tilted face's normal.
  std::mt19937_64 rng(43);
  for (double angle : {1e-10, 1e-8, 1e-6, 1e-5}) {
    for (int trial = 0; trial < 20; ++trial) {
      const Vec3 axis = Vec3(uniform(rng, -1, 1), uniform(rng, -1, 1), 0.0).normalized();
      const Quat tilt(Eigen::AngleAxisd(angle, axis));
      const Vec3 centre(0.3, 0.2, 1.0 - s);
      const ContactResult r = fast(placed(cube, centre, tilt), j, FacePoint::DepthWeighted);
      ASSERT_EQ(r.status, ContactStatus::Colliding);
      EXPECT_EQ(r.type, ContactType::FaceFace);
      // the tilted bottom face: its centre fc (moved sideways by the tilt about the cube's
      // centre, and with it the square's inner edges), its normal nb
      const Vec3 nb = tilt * Vec3(0, 0, -1), fc = centre + nb * 0.5;
      const Eigen::Vector2d lo(fc.x() - 0.5, fc.y() - 0.5), size = Eigen::Vector2d::Constant(0.5) - lo;
      const Eigen::Vector2d c = lo + 0.5 * size;
      const double A = size.prod();
      const Eigen::Vector2d J(size.x() * size.x() * A / 12.0, size.y() * size.y() * A / 12.0);
      const Eigen::Vector2d g(nb.x() / nb.z(), nb.y() / nb.z());
      const double dc = 0.5 - fc.z() + g.dot(c - Eigen::Vector2d(fc.x(), fc.y()));
      const Eigen::Vector2d shift = J.cwiseProduct(g) / (A * dc);
      const Vec3 weighted(c.x() + shift.x(), c.y() + shift.y(), expected.z());
      EXPECT_NEAR((r.contactPoint - weighted).head<2>().norm(), 0.0, 1e-3 * shift.norm() + 1e-12)
          << angle;
      EXPECT_NEAR(r.contactPoint.z() - expected.z(), 0.0, 10.0 * angle + 1e-12) << angle;
    }
  }
}

TEST(NarrowPhaseFast, EdgeOnFaceContactPointIsTheMiddleOfTheClippedEdge) {
  // Cube turned 45 degrees about x: its lowest edge is along x, at x in [x0-0.5, x0+0.5];
  // on cube j (top face |x| <= 0.5) the clipped edge is [x0 - 0.5, 0.5].
  const shape::ConvexPolyhedron cube = shape::box(1.0, 1.0, 1.0);
  const Quat Q(Eigen::AngleAxisd(M_PI / 4, Vec3::UnitX()));
  const double s = 1e-4, x0 = 0.6, y0 = 0.1;
  const ContactResult r =
      fast(placed(cube, Vec3(x0, y0, 0.5 + std::sqrt(0.5) - s), Q), placed(cube, Vec3::Zero()));
  ASSERT_EQ(r.status, ContactStatus::Colliding);
  EXPECT_EQ(r.type, ContactType::EdgeFace);
  EXPECT_NEAR(r.overlap, s, 1e-12);
  EXPECT_NEAR(r.contactPoint.x(), 0.5 * ((x0 - 0.5) + 0.5), 1e-9);
  EXPECT_NEAR(r.contactPoint.y(), y0, 1e-9);
  EXPECT_NEAR(r.contactPoint.z(), 0.5 - 0.5 * s, 1e-9);
}

TEST(NarrowPhaseFast, ClassifiesTheSixContactTypesOfFig5c) {
  // Overlapping by 1e-3 for the types the penetration normal keeps; vertex-vertex and
  // vertex-edge at a gap of 1e-15 (Touching: closest-feature normal), see contact_manifold.h.
  const shape::ConvexPolyhedron cube = shape::box(1.0, 1.0, 1.0);
  const Quat edgeDownX(Eigen::AngleAxisd(M_PI / 4, Vec3::UnitX()));
  const Quat edgeUpY(Eigen::AngleAxisd(M_PI / 4, Vec3::UnitY()));
  // body diagonal (1,1,1) turned onto -z (vertex down) / +z (vertex up)
  const Quat vertexDown = Quat::FromTwoVectors(Vec3(1, 1, 1).normalized(), -Vec3::UnitZ());
  const Quat vertexUp = Quat::FromTwoVectors(Vec3(1, 1, 1).normalized(), Vec3::UnitZ());
  auto reachOf = [](const Quat& q) {  // half height of the turned cube
    const Mat3 R = q.toRotationMatrix();
    return 0.5 * (std::abs(R(2, 0)) + std::abs(R(2, 1)) + std::abs(R(2, 2)));
  };
  struct Case {
    Quat qi, qj;
    Vec3 lateral;
    double s;
    ContactStatus status;
    ContactType type;
  };
  const Case cases[] = {
      {Quat::Identity(), Quat::Identity(), Vec3(0.01, 0.02, 0), 1e-3, ContactStatus::Colliding,
       ContactType::FaceFace},
      {edgeDownX, Quat::Identity(), Vec3(0.01, 0.02, 0), 1e-3, ContactStatus::Colliding,
       ContactType::EdgeFace},
      {vertexDown, Quat::Identity(), Vec3(0.01, 0.02, 0), 1e-3, ContactStatus::Colliding,
       ContactType::VertexFace},
      {edgeDownX, edgeUpY, Vec3(0.01, 0.02, 0), 1e-3, ContactStatus::Colliding,
       ContactType::EdgeEdge},
      {vertexDown, edgeUpY, Vec3(0.0, 0.02, 0), -1e-15, ContactStatus::Touching,
       ContactType::VertexEdge},
      {vertexDown, vertexUp, Vec3(0.0, 0.0, 0), -1e-15, ContactStatus::Touching,
       ContactType::VertexVertex},
  };
  for (const Case& c : cases) {
    const Vec3 at = c.lateral + Vec3(0, 0, reachOf(c.qi) + reachOf(c.qj) - c.s);
    const ContactResult r = fast(placed(cube, at, c.qi), placed(cube, Vec3::Zero(), c.qj));
    ASSERT_EQ(r.status, c.status) << contactTypeName(c.type);
    EXPECT_EQ(r.type, c.type) << contactTypeName(c.type) << " got " << contactTypeName(r.type);
    // (at a 1e-15 gap the closest-point direction is rounding-dominated: checked only when
    // colliding)
    if (c.status == ContactStatus::Colliding)
      EXPECT_NEAR(r.normal.z(), 1.0, 1e-9) << contactTypeName(c.type);
    EXPECT_TRUE(finite(r));
  }
}

TEST(NarrowPhaseFast, OverlapsOf1eMinus12AreResolved) {
  const shape::ConvexPolyhedron cube = shape::box(1.0, 1.0, 1.0);
  const Body j = placed(cube, Vec3::Zero());
  // face-face
  for (double s : {1e-12, 1e-11, 1e-10}) {
    const ContactResult r = fast(placed(cube, Vec3(0.2, 0.1, 1.0 - s)), j);
    EXPECT_EQ(r.status, ContactStatus::Colliding);
    EXPECT_NEAR(r.overlap, s, 2e-15);
    EXPECT_TRUE(finite(r));
  }
  // vertex first
  const Quat Q = Quat::FromTwoVectors(Vec3(1, 1, 1).normalized(), -Vec3::UnitZ());
  const Mat3 R = Q.toRotationMatrix();
  const double reach = 0.5 * (std::abs(R(2, 0)) + std::abs(R(2, 1)) + std::abs(R(2, 2)));
  for (double s : {1e-12, 1e-10}) {
    const ContactResult r = fast(placed(cube, Vec3(0.0, 0.0, 0.5 + reach - s), Q), j);
    EXPECT_EQ(r.status, ContactStatus::Colliding);
    EXPECT_NEAR(r.overlap, s, 2e-15);
    EXPECT_TRUE(finite(r));
  }
}

TEST(NarrowPhaseFast, NearlyParallelFacesGiveTheLowestCornerDepth) {
  const shape::ConvexPolyhedron cube = shape::box(1.0, 1.0, 1.0),
                                slab = shape::box(10.0, 10.0, 1.0);
  for (double angle : {1e-12, 1e-9, 1e-6, 1e-4}) {
    const Quat Q(Eigen::AngleAxisd(angle, Vec3(1, 2, 0).normalized()));
    const Mat3 R = Q.toRotationMatrix();
    const double reach = 0.5 * (std::abs(R(2, 0)) + std::abs(R(2, 1)) + std::abs(R(2, 2)));
    const double s = 1e-6;
    const ContactResult r =
        fast(placed(cube, Vec3(0.0, 0.0, 0.5 + reach - s), Q), placed(slab, Vec3::Zero()));
    ASSERT_EQ(r.status, ContactStatus::Colliding) << angle;
    EXPECT_NEAR(r.overlap, s, 1e-13) << angle;
    EXPECT_NEAR(r.normal.z(), 1.0, 1e-9) << angle;
    EXPECT_TRUE(finite(r));
  }
}

TEST(NarrowPhaseFast, ExactlyTouchingConfigurationsAreTouchingWithoutNaN) {
  const shape::ConvexPolyhedron cube = shape::box(1.0, 1.0, 1.0);
  const Body j = placed(cube, Vec3::Zero());
  const Quat edgeDownX(Eigen::AngleAxisd(M_PI / 4, Vec3::UnitX()));
  const Quat edgeUpY(Eigen::AngleAxisd(M_PI / 4, Vec3::UnitY()));
  const double h = std::sqrt(0.5);
  const Body cases[][2] = {
      {placed(cube, Vec3(0.0, 0.0, 1.0)), j},  // face on face, aligned
      {placed(cube, Vec3(1.0, 1.0, 1.0)), j},  // corner on corner
      {placed(cube, Vec3(1.0, 0.0, 0.0)), j},  // side by side
      {placed(cube, Vec3(0.3, 0.0, 2 * h), edgeDownX),
       placed(cube, Vec3::Zero(), edgeUpY)},  // edge on edge
  };
  for (const auto& c : cases) {
    const ContactResult r = fast(c[0], c[1]);
    EXPECT_EQ(r.status, ContactStatus::Touching);
    EXPECT_NEAR(r.overlap, 0.0, 1e-14);
    EXPECT_TRUE(finite(r));
  }
}

TEST(NarrowPhaseFast, WarmStartCacheGivesTheSameAnswer) {
  std::mt19937_64 rng(44);
  const shape::ConvexPolyhedron a = shape::randomSpheroidPolyhedron(25, 1.0, 3);
  const shape::ConvexPolyhedron b = shape::randomSpheroidPolyhedron(25, 2.0, 4);
  SeparationCache warm;
  FastOptions exactGap;
  exactGap.separatedEarlyOut = false;
  Quat qi = randomRotation(rng), qj = randomRotation(rng);
  for (int step = 0; step < 400; ++step) {  // i approaches, rotates, then leaves
    const double x = 2.5 - 0.01 * (step < 200 ? step : 400 - step);
    qi = (qi * Quat(Eigen::AngleAxisd(0.01, Vec3(0.3, 1, 0.2).normalized()))).normalized();
    Body i{&a, {Vec3(x, 0.1, -0.05), qi}}, j{&b, {Vec3::Zero(), qj}};
    SeparationCache cold;
    SeparationCache warmCopy = warm;
    const ContactResult rc = fastContact(i, j, cold, exactGap);
    const ContactResult rw = fastContact(i, j, warm);
    const ContactResult rwFull = fastContact(i, j, warmCopy, exactGap);
    EXPECT_EQ(rc.status, rw.status) << step;
    EXPECT_NEAR(rc.overlap, rwFull.overlap, 1e-12) << step;
    if (rc.status == ContactStatus::Colliding) {
      EXPECT_NEAR(rc.overlap, rw.overlap, 1e-12) << step;
      EXPECT_NEAR((rc.normal - rw.normal).norm(), 0.0, 1e-9) << step;
    } else {
      EXPECT_LE(-rw.overlap, -rc.overlap + 1e-12) << "early-out gap is a lower bound";
    }
  }
}

TEST(NarrowPhaseFast, CachePacksExactlyIntoTheHistoryDoubles) {
  SeparationCache c;
  c.direction = Vec3(0.6, -0.8, 0.0);
  c.valid = true;
  c.hintI = 8191, c.hintJ = 17;
  c.simplexSize = 4;
  c.simplex = {{{0, 8191}, {8191, 0}, {4095, 12}, {7, 8000}}};
  double packed[SeparationCache::kSize];
  c.toArray(packed);
  const SeparationCache d = SeparationCache::fromArray(packed);
  EXPECT_TRUE(d.valid);
  EXPECT_EQ(d.direction, c.direction);
  EXPECT_EQ(d.hintI, c.hintI);
  EXPECT_EQ(d.hintJ, c.hintJ);
  ASSERT_EQ(d.simplexSize, 4);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(d.simplex[k], c.simplex[k]) << k;
  // an index that does not fit 13 bits: the simplex is not kept (GJK starts cold), the rest is
  c.simplex[2] = {8192, 3};
  c.toArray(packed);
  const SeparationCache e = SeparationCache::fromArray(packed);
  EXPECT_EQ(e.simplexSize, 0);
  EXPECT_EQ(e.hintI, c.hintI);
  // a zeroed record (an opened contact) is an empty cache
  double zero[SeparationCache::kSize] = {};
  EXPECT_FALSE(SeparationCache::fromArray(zero).valid);
  EXPECT_EQ(SeparationCache::fromArray(zero).simplexSize, 0);
}

TEST(NarrowPhaseFast, LastStepsSimplexThroughTheHistoryGivesTheColdAnswerWithoutGjkWork) {
  // A lasting contact as the pair style sees it: the cache goes through the history doubles
  // every step. The answer must be the cold start's. The GJK work: a cold start needs at
  // least four support points to enclose the origin; last step's tetrahedron, moved by one
  // DEM step, still encloses it, so GJK ends at once (1 iteration, no support query).
  std::mt19937_64 rng(45);
  const shape::ConvexPolyhedron a = shape::randomSpheroidPolyhedron(25, 1.5, 5);
  const shape::ConvexPolyhedron b = shape::randomSpheroidPolyhedron(25, 0.75, 6);
  double history[SeparationCache::kSize] = {};
  Quat qi = randomRotation(rng), qj = randomRotation(rng);
  long coldGjk = 0, warmGjk = 0;
  int colliding = 0;
  // pressed together, rolling and sliding by DEM-like steps (1e-4 of the size per step)
  for (int step = 0; step < 300; ++step) {
    qi = (qi * Quat(Eigen::AngleAxisd(2e-4, Vec3(1, 0.2, -0.3).normalized()))).normalized();
    qj = (qj * Quat(Eigen::AngleAxisd(1e-4, Vec3(0.1, 1, 0.5).normalized()))).normalized();
    const Vec3 xi(0.75 + 0.01 * std::sin(0.01 * step), 1e-4 * step, 0.0);
    Body i{&a, {xi, qi}}, j{&b, {Vec3::Zero(), qj}};
    SeparationCache cold;
    SeparationCache warm = SeparationCache::fromArray(history);
    const ContactResult rc = fastContact(i, j, cold);
    const ContactResult rw = fastContact(i, j, warm);
    ASSERT_EQ(rc.status, rw.status) << step;
    if (rc.status == ContactStatus::Colliding) {
      ++colliding;
      EXPECT_NEAR(rw.overlap, rc.overlap, 1e-12) << step;
      EXPECT_NEAR((rw.normal - rc.normal).norm(), 0.0, 1e-9) << step;
      EXPECT_NEAR((rw.contactPoint - rc.contactPoint).norm(), 0.0, 1e-9) << step;
      // GJK alone, cold and from the cached simplex (as fastContact runs it, about the midpoint)
      const SeparationCache before = SeparationCache::fromArray(history);
      const Vec3 mid = 0.5 * (i.pose.position + j.pose.position);
      const Body si = shifted(i, mid), sj = shifted(j, mid);
      const detail::PosedPair pair(si, sj);
      const detail::Simplex start = detail::cachedSimplex(pair, before);
      int hi = 0, hj = 0;
      coldGjk += detail::gjk(pair, before.direction, hi, hj, 0.0, 64).iterations;
      hi = hj = 0;
      warmGjk += detail::gjk(pair, before.direction, hi, hj, 0.0, 64, start).iterations;
    }
    warm.toArray(history);
  }
  ASSERT_GT(colliding, 250);
  // gjk() counts its loop passes: the first point comes before the loop, each pass adds one
  EXPECT_GE(coldGjk, 3L * colliding) << "a cold start encloses the origin with >= 4 points";
  EXPECT_LE(warmGjk, 1.1 * colliding) << "cold " << coldGjk << ", warm " << warmGjk
                                      << " GJK iterations over " << colliding << " contacts";
}

TEST(NarrowPhaseFast, FacetTrackingEndsEpaAtOnceInALastingContact) {
  // A lasting, penetrating contact, the cache through the history doubles as in the pair
  // style: a colliding pair keeps EPA's final face and the vertex behind it, so next step GJK
  // encloses the origin at once (1 iteration) and EPA's first support query returns a vertex of
  // that face while the penetrated face of A - B is unchanged (1 iteration). Independent
  // expectation: the cold start's answer (GJK from one support point, EPA from its tetrahedron);
  // across the changes of the penetrated face EPA expands from the tracked tetrahedron like
  // from any other enclosing start.
  std::mt19937_64 rng(46);
  for (double ar : {0.5, 1.0, 2.0}) {
    const shape::ConvexPolyhedron a = shape::randomSpheroidPolyhedron(25, ar, 7);
    const shape::ConvexPolyhedron b = shape::randomSpheroidPolyhedron(25, 1.0, 8);
    double history[SeparationCache::kSize] = {};
    Quat qi = randomRotation(rng), qj = randomRotation(rng);
    long coldWork = 0, warmWork = 0, firstPass = 0;
    int colliding = 0;
    for (int step = 0; step < 400; ++step) {  // pressed, rolling and sliding by DEM-like steps
      qi = (qi * Quat(Eigen::AngleAxisd(2e-4, Vec3(1, 0.2, -0.3).normalized()))).normalized();
      qj = (qj * Quat(Eigen::AngleAxisd(1e-4, Vec3(0.1, 1, 0.5).normalized()))).normalized();
      Body i{&a, {Vec3(0.0, 0.0, 0.0), qi}}, j{&b, {Vec3::Zero(), qj}};
      // i pushed into j along x until the overlap is ~1e-3 of the size, as a grain under load
      const Vec3 dir = Vec3(1.0, 1e-4 * step, 0.0).normalized();
      double lo = 0.0, hi = 3.0;
      for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (lo + hi);
        i.pose.position = mid * dir;
        SeparationCache probe;
        const ContactResult p = fastContact(i, j, probe);
        (p.status == ContactStatus::Colliding && p.overlap > 1e-3) ? lo = mid : hi = mid;
      }
      i.pose.position = lo * dir;
      SeparationCache cold;
      SeparationCache warm = SeparationCache::fromArray(history);
      const ContactResult rc = fastContact(i, j, cold);
      const ContactResult rw = fastContact(i, j, warm);
      ASSERT_EQ(rc.status, rw.status) << ar << " " << step;
      if (rc.status == ContactStatus::Colliding) {
        ++colliding;
        EXPECT_NEAR(rw.overlap, rc.overlap, 1e-12) << ar << " " << step;
        EXPECT_NEAR((rw.normal - rc.normal).norm(), 0.0, 1e-9) << ar << " " << step;
        EXPECT_NEAR((rw.contactPoint - rc.contactPoint).norm(), 0.0, 1e-9) << ar << " " << step;
        coldWork += rc.iterations;
        warmWork += rw.iterations;
        firstPass += rw.iterations == 2;
      }
      warm.toArray(history);
    }
    ASSERT_GT(colliding, 390) << ar;
    // iterations = GJK passes + EPA support queries
    EXPECT_GE(coldWork, 6L * colliding) << ar;
    EXPECT_LE(warmWork, 2.2 * colliding) << "AR " << ar << ": cold " << coldWork << ", warm "
                                         << warmWork << " iterations over " << colliding;
    EXPECT_GE(firstPass, 0.8 * colliding) << ar;
  }
}

TEST(NarrowPhaseFast, VertexAndEdgeContactsActOnTheGradientOfTheDepth) {
  // The Hertz force F = K s_n^{3/2} n at the contact point p is -grad U of U = 2/5 K s_n^{5/2}
  // only if ds_n/dx_i = -n, ds_n/dx_j = n, ds_n/dtheta_i = n x (p - x_i) and
  // ds_n/dtheta_j = (p - x_j) x n (envelope theorem on s_n = h_j(n) + h_i(-n)). Checked by
  // central differences on random grains for every contact with a vertex or two crossing edges
  // (edge-face and face-face keep the clipped centroid: the depth has a kink there).
  // The section centroid of the first version sat up to 0.2 L off that line (elastic
  // collisions gained or lost up to 12 % of their energy, validation/stability finding 1).
  std::mt19937_64 rng(45);
  const shape::ConvexPolyhedron shapes[] = {shape::randomSpheroidPolyhedron(25, 0.2, 5),
                                            shape::randomSpheroidPolyhedron(25, 1.0, 6),
                                            shape::randomSpheroidPolyhedron(8, 2.0, 7)};
  const double h = 1e-6;
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const shape::ConvexPolyhedron& a = shapes[trial % 3];
    const shape::ConvexPolyhedron& b = shapes[(trial / 3) % 3];
    const Quat qi = randomRotation(rng), qj = randomRotation(rng);
    const Vec3 u = Vec3(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)).normalized();
    auto at = [&](double d) { return Body{&a, {d * u, qi}}; };
    const Body j{&b, {Vec3::Zero(), qj}};
    double lo = 0.0, hi = a.boundingRadius() + b.boundingRadius();  // touching distance
    for (int it = 0; it < 60; ++it)
      ((fast(at(0.5 * (lo + hi)), j).status == ContactStatus::Separated) ? hi : lo) = 0.5 * (lo + hi);
    const Body i = at(lo - uniform(rng, 1e-4, 2e-2));
    const ContactResult r = fast(i, j);
    ASSERT_EQ(r.status, ContactStatus::Colliding) << trial;
    if (r.type == ContactType::EdgeFace || r.type == ContactType::FaceFace) continue;
    ++checked;
    const Vec3 ri = r.contactPoint - i.pose.position, rj = r.contactPoint - j.pose.position;
    for (int k = 0; k < 3; ++k) {
      const Vec3 e = Vec3::Unit(k);
      auto moved = [&](const Body& body, double sign, bool rotate) {
        Body m = body;
        if (rotate)
          m.pose.orientation = (Quat(Eigen::AngleAxisd(sign * h, e)) * body.pose.orientation).normalized();
        else
          m.pose.position += sign * h * e;
        return m;
      };
      auto slope = [&](bool moveI, bool rotate) {
        const Body ip = moveI ? moved(i, 1, rotate) : i, im = moveI ? moved(i, -1, rotate) : i;
        const Body jp = moveI ? j : moved(j, 1, rotate), jm = moveI ? j : moved(j, -1, rotate);
        return (fast(ip, jp).overlap - fast(im, jm).overlap) / (2.0 * h);
      };
      const double tol = 1e-7;
      EXPECT_NEAR(slope(true, false), -r.normal[k], tol) << trial;
      EXPECT_NEAR(slope(false, false), r.normal[k], tol) << trial;
      EXPECT_NEAR(slope(true, true), r.normal.cross(ri)[k], tol) << trial << " " << static_cast<int>(r.type);
      EXPECT_NEAR(slope(false, true), rj.cross(r.normal)[k], tol) << trial << " " << static_cast<int>(r.type);
    }
  }
  EXPECT_GT(checked, 200);
}

}  // namespace
}  // namespace idem::narrowphase
