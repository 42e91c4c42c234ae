// Planar convex-polygon helpers used by the projected area (eq.-free, exact) and by the
// square-sieve size (Fig. 3a of the seed paper): 2-D convex hull, area, and the minimal
// enclosing square over all rotations.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace idem::shape {

using Vec2 = Eigen::Vector2d;

/// Convex hull of planar points, counter-clockwise, without collinear vertices
/// (Andrew's monotone chain, Andrew 1979). Fewer than 3 distinct points give the distinct
/// points themselves (a point or a segment).
std::vector<Vec2> convexHull2d(std::vector<Vec2> points);

/// Signed area of a simple polygon (shoelace formula); positive for counter-clockwise.
double polygonArea(const std::vector<Vec2>& polygon);

/// Width of a point set in direction `unit` (max - min of the projections).
double width2d(const std::vector<Vec2>& points, const Vec2& unit);

/// The smallest square (any rotation) that contains a convex polygon.
struct EnclosingSquare {
  double side = 0.0;   ///< side length of the square
  double angle = 0.0;  ///< the square's edges are along (cos angle, sin angle) and its normal
};

/// Minimal enclosing square of a convex polygon given counter-clockwise (convexHull2d output).
///
/// Exact up to rounding: the side at rotation t is g(t) = max(w(t), w(t + pi/2)), w the
/// width. Between two consecutive edge-normal angles (mod pi/2) both widths are single
/// sinusoids e.u(t) (fixed antipodal vertex pairs), which are concave where positive, so
/// the minimum of g on that interval is at an end or where the two widths cross; all those
/// candidates are evaluated. O(m^2) for m hull vertices.
EnclosingSquare minimalEnclosingSquare(const std::vector<Vec2>& convexPolygon);

}  // namespace idem::shape
