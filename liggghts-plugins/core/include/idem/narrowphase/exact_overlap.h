// EXACT narrow phase: the intersection polyhedron of two convex polyhedra.
//
// Algorithm. Body i (as a set of face polygons in the world frame) is clipped by the
// half-spaces of body j's faces, one plane at a time: each face polygon is clipped by
// Sutherland–Hodgman (CACM 1974) and the points on the plane close a new cap face (their
// 2-D convex hull in the plane). This is the textbook half-space intersection of two convex
// polytopes (O(F_i * F_j) worst case). The planes of j facing i are applied first (the
// first cut leaves only the slice of i near the contact) and planes that do not cut i
// (h_i(m) <= c, one hill-climbing support query) are skipped. CGAL's halfspace_intersection_3 would
// give the same polytope with exact predicates, at a much higher cost and with a dual-hull step; it
// is not used.
//
// From the intersection polyhedron P:
//   * overlapVolume V and its centroid (divergence theorem, fan tetrahedra from the vertex
//     mean) -> contactPoint = centroid of P;
//   * normal: direction of S = S_j - S_i, S_k = sum of the vector areas of the faces of P that
//     lie on the surface of body k (outward normals of P). Moving body i by t changes V by
//     t . S_i (the flux of t through the part of i's surface inside j), so grad_{x_i} V = S_i
//     = -S_j (P is closed): the force -E'(V) grad V of a volume-based potential acts on i
//     along S_j, which points out of j. This is the normal of the energy-conserving
//     volume-based contact of Y. T. Feng, K. Han, D. R. J. Owen, "Energy-conserving contact
//     interaction models for arbitrarily shaped discrete elements", CMAME 205-208 (2012), and it is
//     the vector area of the intersection curve of the two surfaces used by D. Nassauer, M. Kuna,
//     "Contact forces of polyhedral particles in discrete element method", Granular Matter
//     15 (2013). Using S_j - S_i (not S_j alone) makes swapping i and j flip the normal
//     exactly up to rounding. contactArea = |S| / 2 (area of the contact surface projected on
//     the contact plane).
//   * overlap s_n from V (VolumeToDepth):
//       EquivalentSphereLens (default): the depth delta at which two spheres with the
//         bodies' equivalent-volume radii (r = L/2, L of eq. 10) overlap by exactly V (lens
//         volume, inverted by safeguarded Newton). For sphere-like shapes the Hertz law of the
//         sphere case is then reproduced (V ~ pi R* delta^2 for small delta). For flat
//         (face-face) contacts it is much larger than the geometric depth (delta ~ sqrt(A s /
//         (pi R*))): a stiffer, area-aware normal law, as in volume-based models.
//       OverlapThickness: the distance between the two planes perpendicular to the normal
//         that bound P (the geometric depth; equals the FAST depth for face-face and
//         vertex-face contacts).
//   * witnessI / witnessJ: the vertices of P extreme along -normal / +normal (on the surface
//     of i / j).
// Separated pairs are rejected first by GJK (gjk_epa.h), which also gives their gap
// (overlap < 0). Degenerate cases: an empty P is Separated (overlap 0); a P thinner
// than the touching tolerance, a zero vector area (one body inside the other) or V <= 0
// takes its normal and contact point from the FAST method (documented fallback).
#pragma once

#include <vector>

#include "idem/narrowphase/types.h"

namespace idem::narrowphase {

enum class VolumeToDepth { EquivalentSphereLens, OverlapThickness };

struct ExactOptions {
  Tolerances tolerances;
  VolumeToDepth depthRule = VolumeToDepth::EquivalentSphereLens;
  /// Radii for the lens rule; <= 0 means equivalentDiameter() / 2 of the shape.
  double radiusI = 0.0;
  double radiusJ = 0.0;
};

ContactResult exactContact(const Body& i, const Body& j, const ExactOptions& options = {});

// --- building blocks ---------------------------------------------------------------------

/// A face of the intersection polyhedron: a convex loop, counter-clockwise seen from outside.
struct OverlapFace {
  std::vector<Vec3> loop;
  int owner = 0;  ///< 0: on the surface of body i, 1: on the surface of body j
  int index = 0;  ///< face index in its body
};

struct OverlapPolyhedron {
  std::vector<OverlapFace> faces;
  double volume = 0.0;
  Vec3 centroid = Vec3::Zero();
  Vec3 vectorAreaI = Vec3::Zero();  ///< sum of the vector areas of faces on body i
  Vec3 vectorAreaJ = Vec3::Zero();  ///< ... on body j
  int planesUsed = 0;               ///< planes of j that actually cut
  bool empty() const { return faces.empty(); }
};

/// Intersection of the two posed polyhedra; `scale` sets the on-plane tolerance
/// (1e-15 * scale, a few roundings of a coordinate).
OverlapPolyhedron intersectPolyhedra(const Body& i, const Body& j, double scale);

/// Volume of the lens of two spheres of radii ri, rj whose surfaces overlap by `depth`
/// (centre distance ri + rj - depth); an infinite radius is a half-space (a spherical cap).
double lensVolume(double depth, double ri, double rj);
/// Inverse of lensVolume on [0, 2 min(ri, rj)] (clamped there).
double lensDepthFromVolume(double volume, double ri, double rj);

}  // namespace idem::narrowphase
