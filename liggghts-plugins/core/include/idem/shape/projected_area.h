// Projected (shadow) area of a convex polyhedron in a world direction, for drag laws that
// use the area normal to the relative flow (DESIGN.md data flow, "orientation or projected
// area").
//
// Two exact methods, each the other's test:
//  * face sum:  A(d) = 1/2 sum_f |n_f . d| A_f  (every line along d crosses a convex body's
//    surface twice, once through faces with n.d > 0 and once through faces with n.d < 0);
//  * hull:      area of the 2-D convex hull of the vertices projected on the plane normal
//    to d.
// Averaged over all directions A(d) is S/4 (Cauchy's surface-area formula).
#pragma once

#include <Eigen/Geometry>

#include "idem/shape/convex_polyhedron.h"

namespace idem::shape {

/// Projected area along `worldDirection` (need not be unit) of the particle whose
/// orientation maps body to world (x_world = orientation * x_body, the paper's R of eq. 15).
/// Face-sum method: O(faces), no allocation.
double projectedArea(const ConvexPolyhedron& polyhedron, const Mat3& orientation,
                     const Vec3& worldDirection);
double projectedArea(const ConvexPolyhedron& polyhedron, const Eigen::Quaterniond& orientation,
                     const Vec3& worldDirection);

/// The same area by the projected vertices' convex hull (independent method).
double projectedAreaOfHull(const ConvexPolyhedron& polyhedron, const Mat3& orientation,
                           const Vec3& worldDirection);

/// Orthonormal (u, v) spanning the plane normal to the unit vector d, with u x v = d.
void planeBasis(const Vec3& d, Vec3& u, Vec3& v);

}  // namespace idem::shape
