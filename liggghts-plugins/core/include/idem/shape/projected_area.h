// Projected (shadow) area of a convex polyhedron in a world direction: the area A' normal to
// the slip velocity in the drag of eq. 17 (idem/fluid/drag.h), and the "orientation or
// projected area" of the coupling's data flow (DESIGN.md).
//
// Two exact methods, each the other's test:
//  * face sum:  A(d) = 1/2 sum_f |a_f . d| for the face area vectors a_f = n_f A_f (every line
//    along d crosses a convex body's surface twice, once through faces with a.d > 0 and once
//    through faces with a.d < 0). One function computes it; the overloads for a
//    ConvexPolyhedron and for a particle's orientation end there.
//  * hull:      area of the 2-D convex hull of the vertices projected on the plane normal
//    to d.
// Averaged over all directions A(d) is S/4 (Cauchy's surface-area formula).
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "idem/shape/convex_polyhedron.h"

namespace idem::shape {

/// The face sum: A(d) = 1/2 sum_f |a_f . d| for face area vectors a_f (body frame) and the
/// UNIT body-frame direction d. O(faces), no allocation.
double projectedArea(const std::vector<Vec3>& faceAreaVectors, const Vec3& unitBodyDirection);

/// `worldVector` in the body frame of a particle whose unit quaternion maps body to world
/// (x_world = q x_body q*, the paper's R of eq. 15): q* x_world q, by
/// t = 2 (-q_v) x v, v_body = v + q_w t + (-q_v) x t. The quaternion is used as given (not
/// normalised), as the coupling receives it.
Vec3 worldToBody(const Eigen::Quaterniond& orientation, const Vec3& worldVector);

/// Projected area along the UNIT world direction of a particle with body-to-world orientation
/// `orientation` and face area vectors `faceAreaVectors` (the coupling's form: the vectors come
/// from the shapes file at unit equivalent diameter, so A' = result d^2).
double projectedArea(const std::vector<Vec3>& faceAreaVectors,
                     const Eigen::Quaterniond& orientation, const Vec3& unitWorldDirection);

/// Mean projected area over all directions, S/4 = 1/4 sum_f |a_f| (Cauchy): the drag area of
/// a polyhedron without a flow direction.
double meanProjectedArea(const std::vector<Vec3>& faceAreaVectors);

/// Projected area along `worldDirection` (need not be unit) of the particle whose
/// orientation maps body to world (x_world = orientation * x_body, the paper's R of eq. 15).
/// The face sum on faceAreaVectors(polyhedron) (which it allocates).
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
