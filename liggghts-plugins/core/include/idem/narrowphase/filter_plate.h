// The seed paper's permeable filter (section 3.2.2, Fig. 8) as a plate: a thin plane with
// square holes of side `opening` on a square grid, separated by bars of width `bar`. The
// paper's filter "sieve hole size is larger than the largest fines and smaller than the
// smallest coarse particles"; its bars are what a fine meets when it does not meet a hole,
// so a filter with bars can hold fines that an ideal size-selective plane lets through.
//
// Geometry in the plate's own coordinates (u, v) along the plane: the grid's pitch is
// p = opening + bar, and cell (k, l) has its hole at [k p + bar/2, k p + bar/2 + opening] in u
// and the same in v, so that a crossing of bars is at the origin. The plate has no thickness:
// a sphere meets it at the point of its solid part (the plane less the holes) closest to the
// centre, which is the centre's projection over a bar and the nearest point of the hole's rim
// over a hole (the in-plane distance to the nearest of the square's four edges).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace idem::narrowphase {

struct FilterPlate {
  double opening = 0.0;  ///< side of a square hole [m]
  double bar = 0.0;      ///< width of the bars between holes [m]; 0: no plate (ideal filter)
  double pitch() const { return opening + bar; }
  /// The share of the plate's area that is open: (opening / pitch)^2.
  double openArea() const { return (opening / pitch()) * (opening / pitch()); }
};

/// In-plane offset from the point (u, v) of the plate's plane to the nearest point of the
/// plate's solid part: zero over a bar (or on a rim), otherwise towards the nearest edge of
/// the hole that (u, v) lies in.
inline Eigen::Vector2d offsetToSolid(const FilterPlate& plate, double u, double v) {
  const double p = plate.pitch(), lo = 0.5 * plate.bar, hi = lo + plate.opening;
  const double wu = u - p * std::floor(u / p), wv = v - p * std::floor(v / p);  // in [0, p)
  if (!(wu > lo && wu < hi && wv > lo && wv < hi)) return Eigen::Vector2d::Zero();
  // inside the hole: the nearest of its four edges
  const double toLoU = wu - lo, toHiU = hi - wu, toLoV = wv - lo, toHiV = hi - wv;
  const double nearest = std::min({toLoU, toHiU, toLoV, toHiV});
  if (nearest == toLoU) return {-toLoU, 0.0};
  if (nearest == toHiU) return {toHiU, 0.0};
  if (nearest == toLoV) return {0.0, -toLoV};
  return {0.0, toHiV};
}

}  // namespace idem::narrowphase
