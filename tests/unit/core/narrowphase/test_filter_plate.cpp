// The filter plate with square holes (filter_plate.h): the nearest point of its solid part against a
// brute-force search over the rim, its open area against random points, and the share of
// positions through which a sphere passes against the geometric ((opening - d) / pitch)^2.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "idem/narrowphase/filter_plate.h"

namespace idem::narrowphase {
namespace {

constexpr FilterPlate kPlate{2.0e-3, 1.0e-3};  // the suffusion case's: 2 mm holes, 1 mm bars

/// Distance from (u, v) to the solid part by brute force: zero over a bar, else the least
/// distance to densely sampled points of the rims of the holes of the 3 x 3 cells around.
double bruteDistance(const FilterPlate& s, double u, double v) {
  const double p = s.pitch(), lo = 0.5 * s.bar, hi = lo + s.opening;
  const double ku = std::floor(u / p), kv = std::floor(v / p);
  const double wu = u - ku * p, wv = v - kv * p;
  if (!(wu > lo && wu < hi && wv > lo && wv < hi)) return 0.0;
  double best = INFINITY;
  const int n = 4000;
  for (int k = 0; k <= n; ++k) {
    const double t = lo + s.opening * k / n;
    const double rim[4][2] = {{lo, t}, {hi, t}, {t, lo}, {t, hi}};
    for (const auto& q : rim) best = std::min(best, std::hypot(wu - q[0], wv - q[1]));
  }
  return best;
}

TEST(FilterPlate, OverABarTheOffsetIsZero) {
  // the crossing of bars at the origin, the middle of a bar, and a bar far from the origin
  EXPECT_TRUE(offsetToSolid(kPlate, 0.0, 0.0).isZero());
  EXPECT_TRUE(offsetToSolid(kPlate, 0.0, 1.5e-3).isZero());
  EXPECT_TRUE(offsetToSolid(kPlate, 1.5e-3 + 7 * 3.0e-3, 3.0e-3 * -4).isZero());
}

TEST(FilterPlate, InAHoleTheOffsetReachesTheNearestRim) {
  // centre of the hole of cell (0, 0) is (1.5, 1.5) mm: 1 mm from each edge
  EXPECT_NEAR(offsetToSolid(kPlate, 1.5e-3, 1.5e-3).norm(), 1.0e-3, 1e-15);
  // 0.2 mm from the low-u edge: the offset points to -u
  const Eigen::Vector2d o = offsetToSolid(kPlate, 0.7e-3, 1.4e-3);
  EXPECT_NEAR(o[0], -0.2e-3, 1e-15);
  EXPECT_EQ(o[1], 0.0);
  // the same in a cell of negative index
  const Eigen::Vector2d m = offsetToSolid(kPlate, 0.7e-3 - 6.0e-3, 1.4e-3 - 9.0e-3);
  EXPECT_NEAR(m[0], -0.2e-3, 1e-15);
  EXPECT_NEAR(m[1], 0.0, 1e-15);
}

TEST(FilterPlate, OffsetAgreesWithBruteForceAndLandsOnTheSolidPart) {
  std::mt19937_64 rng(71);
  std::uniform_real_distribution<double> coord(-0.02, 0.02);
  const double sampling = kPlate.opening / 4000;
  int inHoles = 0;
  for (int n = 0; n < 400; ++n) {
    const double u = coord(rng), v = coord(rng);
    const Eigen::Vector2d o = offsetToSolid(kPlate, u, v);
    EXPECT_NEAR(o.norm(), bruteDistance(kPlate, u, v), sampling) << u << " " << v;
    // the point reached is on the solid part (a rim belongs to it)
    EXPECT_TRUE(offsetToSolid(kPlate, u + o[0], v + o[1]).isZero()) << u << " " << v;
    inHoles += o.norm() > 0.0;
  }
  EXPECT_GT(inHoles, 100);  // both cases were tried
}

TEST(FilterPlate, OpenAreaAndPassingShareMatchTheGeometry) {
  // Random points of the plane: the share in a hole is the open area (opening / pitch)^2 =
  // 4/9; a sphere of diameter d centred at the plane passes (touches no solid) from the share
  // ((opening - d) / pitch)^2 of the positions. Binomial error of 200 000 samples < 0.0012.
  std::mt19937_64 rng(1009);
  std::uniform_real_distribution<double> coord(-0.03, 0.03);
  const int n = 200000;
  const double d = 1.2e-3;
  int open = 0, passes = 0;
  for (int k = 0; k < n; ++k) {
    const double dist = offsetToSolid(kPlate, coord(rng), coord(rng)).norm();
    open += dist > 0.0;
    passes += dist >= 0.5 * d;
  }
  EXPECT_NEAR(kPlate.openArea(), 4.0 / 9.0, 1e-15);
  EXPECT_NEAR(double(open) / n, 4.0 / 9.0, 0.005);
  const double expected = std::pow((kPlate.opening - d) / kPlate.pitch(), 2);  // 0.0711
  EXPECT_NEAR(double(passes) / n, expected, 0.003);
}

}  // namespace
}  // namespace idem::narrowphase
