// Planar helpers: 2-D hull, shoelace area, minimal enclosing square.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "idem/shape/polygon2d.h"

namespace idem::shape {
namespace {

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// Brute-force enclosing-square side over densely sampled rotations (independent method).
double sampledSquareSide(const std::vector<Vec2>& pts, int samples) {
  double best = 1e300;
  for (int i = 0; i < samples; ++i) {
    const double t = 0.5 * M_PI * i / samples;
    const Vec2 u(std::cos(t), std::sin(t)), v(-std::sin(t), std::cos(t));
    best = std::min(best, std::max(width2d(pts, u), width2d(pts, v)));
  }
  return best;
}

TEST(ShapePolygon2d, HullDropsInteriorAndCollinearPointsAndIsCounterClockwise) {
  std::vector<Vec2> pts{{0, 0}, {2, 0}, {2, 1}, {0, 1}, {1, 0}, {1, 0.5}, {2, 0.5}, {0.3, 0.7}};
  const std::vector<Vec2> hull = convexHull2d(pts);
  EXPECT_EQ(hull.size(), 4u);
  EXPECT_DOUBLE_EQ(polygonArea(hull), 2.0);  // positive: counter-clockwise
}

TEST(ShapePolygon2d, EnclosingSquareOfRectangleIncludesTheFortyFiveDegreeCase) {
  // An a x b rectangle (a <= b) fits a square of side b axis-aligned, or (a + b)/sqrt(2)
  // turned by 45 degrees; between those g(t) is concave, so the minimum is the smaller one.
  for (const auto& [a, b] : std::vector<std::pair<double, double>>{
           {1.0, 1.0}, {0.5, 1.0}, {0.3, 1.0}, {0.1, 1.0}, {0.0, 1.0}}) {
    std::vector<Vec2> rect{{0, 0}, {b, 0}, {b, a}, {0, a}};
    // rotate by an arbitrary angle: the answer must not depend on it
    const double t = 0.37;
    for (Vec2& p : rect)
      p = Vec2(std::cos(t) * p.x() - std::sin(t) * p.y(),
               std::sin(t) * p.x() + std::cos(t) * p.y());
    const std::vector<Vec2> hull = convexHull2d(rect);
    EXPECT_NEAR(minimalEnclosingSquare(hull).side, std::min(b, (a + b) / std::sqrt(2.0)), 1e-12)
        << "a=" << a << " b=" << b;
  }
}

TEST(ShapePolygon2d, EnclosingSquareMatchesDenseSamplingOnRandomPolygons) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<Vec2> pts;
    const int n = 3 + static_cast<int>(rng() % 30);
    for (int i = 0; i < n; ++i) pts.emplace_back(uniform(rng, -1, 1), uniform(rng, -0.3, 0.3));
    const std::vector<Vec2> hull = convexHull2d(pts);
    const EnclosingSquare sq = minimalEnclosingSquare(hull);
    const int samples = 20000;
    const double sampled = sampledSquareSide(hull, samples);
    // Exact is never worse than any sample, and samples approach it (Lipschitz <= 2 * radius).
    EXPECT_LE(sq.side, sampled + 1e-12);
    EXPECT_GE(sq.side, sampled - 2.0 * 2.0 * (0.5 * M_PI / samples));
    // The reported angle really achieves the reported side.
    const Vec2 u(std::cos(sq.angle), std::sin(sq.angle)), v(-u.y(), u.x());
    EXPECT_NEAR(std::max(width2d(hull, u), width2d(hull, v)), sq.side, 1e-12);
  }
}

}  // namespace
}  // namespace idem::shape
