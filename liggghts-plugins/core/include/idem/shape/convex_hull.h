// Convex hull of a point cloud as a polygonal mesh (coplanar hull triangles merged).
//
// The triangulated hull comes from CGAL's convex_hull_3 with exact predicates
// (CGAL::Exact_predicates_inexact_constructions_kernel), so the combinatorics are exact
// for the double-precision input; CGAL stays inside convex_hull.cpp.
#pragma once

#include <vector>

#include "idem/shape/mass_properties.h"

namespace idem::shape {

/// A polygonal surface: faces are counter-clockwise seen from outside.
struct PolygonMesh {
  std::vector<Vec3> vertices;
  std::vector<Face> faces;
  std::vector<int> inputIndex;  ///< for each vertex, its index in the input point cloud
};

/// Convex hull of `points` (which must span 3-D; callers validate that first).
///
/// Adjacent hull triangles are merged into one polygonal face when all their vertices lie
/// within `planeTolerance` (an absolute distance) of the plane of the face's first
/// triangle; vertices left on only two faces (points in the middle of a straight edge) are
/// dropped. Only hull vertices are returned, renumbered in input order.
PolygonMesh convexHull(const std::vector<Vec3>& points, double planeTolerance);

}  // namespace idem::shape
