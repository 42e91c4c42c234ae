#include "idem/shape/polygon2d.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace idem::shape {

namespace {

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

Vec2 unitAt(double angle) { return Vec2(std::cos(angle), std::sin(angle)); }

// Vector from the vertex of least projection to the vertex of largest projection on `unit`:
// the width is e.unit for every direction near `unit` (same antipodal pair).
Vec2 antipodalVector(const std::vector<Vec2>& points, const Vec2& unit) {
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double s = points[i].dot(unit);
    if (s < points[lo].dot(unit)) lo = i;
    if (s > points[hi].dot(unit)) hi = i;
  }
  return points[hi] - points[lo];
}

double squareSideAt(const std::vector<Vec2>& points, double angle) {
  const Vec2 u = unitAt(angle);
  const Vec2 v(-u.y(), u.x());
  return std::max(width2d(points, u), width2d(points, v));
}

}  // namespace

std::vector<Vec2> convexHull2d(std::vector<Vec2> points) {
  std::sort(points.begin(), points.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<Vec2> hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {  // lower hull
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, t = k + 1; i-- > 0;) {  // upper hull
    while (k >= t && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);  // the last point repeats the first
  return hull;
}

double polygonArea(const std::vector<Vec2>& polygon) {
  double twice = 0.0;
  for (std::size_t i = 0, n = polygon.size(); i < n; ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % n];
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * twice;
}

double width2d(const std::vector<Vec2>& points, const Vec2& unit) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const Vec2& p : points) {
    const double s = p.dot(unit);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  return points.empty() ? 0.0 : hi - lo;
}

EnclosingSquare minimalEnclosingSquare(const std::vector<Vec2>& polygon) {
  if (polygon.size() < 2) return {0.0, 0.0};
  constexpr double kQuarter = 0.5 * M_PI;  // g(t) has period pi/2
  // Kinks of w(t) and of w(t + pi/2): t aligned with an edge normal, taken mod pi/2.
  std::vector<double> breaks{0.0, kQuarter};
  for (std::size_t i = 0, n = polygon.size(); i < n; ++i) {
    const Vec2 e = polygon[(i + 1) % n] - polygon[i];
    if (e.squaredNorm() == 0.0) continue;
    // Angle of the edge normal (-e.y, e.x); the opposite normal is the same mod pi/2.
    double t = std::fmod(std::atan2(e.x(), -e.y()), kQuarter);
    if (t < 0.0) t += kQuarter;
    breaks.push_back(t);
  }
  std::sort(breaks.begin(), breaks.end());

  EnclosingSquare best{squareSideAt(polygon, 0.0), 0.0};
  auto consider = [&](double t) {
    const double side = squareSideAt(polygon, t);
    if (side < best.side) best = {side, t};
  };
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    const double t0 = breaks[k], t1 = breaks[k + 1];
    if (t1 - t0 <= 0.0) continue;
    consider(t1);
    // On (t0, t1): w(t) = e1.u(t) and w(t + pi/2) = e2.u(t + pi/2) = f2.u(t), f2 = (e2y, -e2x).
    const double tm = 0.5 * (t0 + t1);
    const Vec2 e1 = antipodalVector(polygon, unitAt(tm));
    const Vec2 e2 = antipodalVector(polygon, unitAt(tm + kQuarter));
    const Vec2 k12 = e1 - Vec2(e2.y(), -e2.x());
    if (k12.squaredNorm() == 0.0) continue;  // equal widths on the whole interval
    // Crossing: k12.u(t) = 0, i.e. u perpendicular to k12; solutions are pi apart.
    double tc = std::atan2(k12.x(), -k12.y());
    for (int shift = -3; shift <= 3; ++shift) {
      const double t = tc + shift * M_PI;
      if (t > t0 && t < t1) consider(t);
    }
  }
  return best;
}

}  // namespace idem::shape
