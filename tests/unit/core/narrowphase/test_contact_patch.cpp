// The contact patch area of two polyhedra (contact_patch.h): analytic sections of boxes.
#include <gtest/gtest.h>

#include <cmath>

#include "idem/narrowphase/contact_patch.h"
#include "idem/shape/generators.h"
#include "placement.h"

namespace idem::narrowphase {
namespace {

using testing::placed;

const shape::ConvexPolyhedron& unitCube() {
  static const shape::ConvexPolyhedron c = shape::box(1, 1, 1);
  return c;
}
const shape::ConvexPolyhedron& plate() {  // 4 x 4 x 1
  static const shape::ConvexPolyhedron p = shape::box(4, 4, 1);
  return p;
}

TEST(ContactPatch, ACubeOnALargerFaceHasItsOwnFace) {
  // unit cube (i) resting on a 4 x 4 x 1 plate (j) whose top face is z = 0, sunk by 1e-4
  const Body cube = placed(unitCube(), Vec3(0.3, -0.2, 0.5 - 1e-4));
  const Body floor = placed(plate(), Vec3(0, 0, -0.5));
  const Vec3 mid(0.3, -0.2, -0.5e-4);
  EXPECT_NEAR(overlapPatchArea(cube, floor, mid, Vec3::UnitZ()), 1.0, 1e-12);
  // the same pair seen the other way round (the plate as body i)
  EXPECT_NEAR(overlapPatchArea(floor, cube, mid, -Vec3::UnitZ()), 1.0, 1e-12);
}

TEST(ContactPatch, AnEdgeOnAFaceIsASliverThatShrinksContinuouslyWithTheTilt) {
  // a unit cube turned by 45 degrees about x rests on an edge (length 1 along x), sunk by d:
  // its section by the mid-plane (d/2 below its edge) is a strip 1 x 2 (d/2) tan 45 = 1 x d
  const double d = 1e-3;
  const Quat q(Eigen::AngleAxisd(M_PI / 4, Vec3::UnitX()));
  const double h = std::sqrt(0.5);
  const Body cube = placed(unitCube(), Vec3(0, 0, h - d), q);
  const Body floor = placed(plate(), Vec3(0, 0, -0.5));
  EXPECT_NEAR(overlapPatchArea(cube, floor, Vec3(0, 0, -d / 2), Vec3::UnitZ()), d, 1e-9);
  // tilted about y so that one end of the edge rises and the other sinks: the strip turns into
  // a wedge, then a triangle once the raised end leaves the mid-plane (tilt > d); its area
  // changes continuously through the feature angle (1e-3 rad), where the classification of the
  // contact switches from edge-face to vertex-face and the clipped polygon's area would jump
  // to 0. Strip of depth d/2 + x tilt (x along the edge) and width twice that:
  //   area = integral over the submerged part of 2 (d/2 + x tilt) dx.
  double last = d;
  for (double tilt = 1e-5; tilt <= 4e-3; tilt += 1e-5) {
    const Quat t = Quat(Eigen::AngleAxisd(tilt, Vec3::UnitY())) * q;
    const Body tilted = placed(unitCube(), Vec3(0, 0, h - d), t);
    const double a = overlapPatchArea(tilted, floor, Vec3(0, 0, -d / 2), Vec3::UnitZ());
    EXPECT_LT(std::abs(a - last), 0.01 * d) << "tilt " << tilt;
    const double lo = std::max(-0.5, -0.5 * d / tilt), hi = 0.5;  // submerged: d/2 + x tilt > 0
    const double want = d * (hi - lo) + tilt * (hi * hi - lo * lo);
    EXPECT_NEAR(a, want, 1e-2 * want) << "tilt " << tilt;  // the strip formula is first order in the tilt
    last = a;
  }
}

TEST(ContactPatch, SeparatedBodiesHaveNone) {
  const Body cube = placed(unitCube(), Vec3(0, 0, 0.6));
  const Body floor = placed(plate(), Vec3(0, 0, -0.5));
  EXPECT_EQ(overlapPatchArea(cube, floor, Vec3(0, 0, 0.05), Vec3::UnitZ()), 0.0);
}

}  // namespace
}  // namespace idem::narrowphase
