// A polyhedron against walls: a plane, and the inside of a z-cylinder (fix wall/polyhedron).
//
// The polyhedron is body i, the wall is body j: `normal` points from the wall into the
// particle's side, s_n = depth of the deepest vertex (a convex polyhedron penetrates a plane
// or leaves the inside of a cylinder first with a vertex, so the vertex set is exact).
//
// Contact point.
//   * Plane: the area centroid of the polyhedron's cross-section with the wall plane (the
//     face of the penetrating part that lies on the wall; edges crossing the plane give its
//     corners), moved to the mid-plane (s_n / 2 beyond the wall, as sphere_contact does).
//     It moves continuously as the particle rocks (no corner-to-corner chatter) and is the
//     face centroid for a face resting flat. When the cross-section has no area (a vertex or
//     an edge touching, or a face exactly on the plane with s_n ~ 0) the depth-weighted mean
//     of the penetrating vertices is used (the deepest vertices when s_n ~ 0).
//   * Cylinder (inside): the depth-weighted mean c of the penetrating vertices (weights
//     w_k = depth_k, continuous because a vertex enters with zero weight); the normal is
//     the inward radial direction through c, and the point is placed on that radial line at
//     radius R + s_n / 2. (The curved cross-section is not integrated; for a flat face against
//     the wall the weights are symmetric, so the point is at the face's middle line.)
// The particle's feature is classified as in contact_manifold.h; the wall is a Face.
#pragma once

#include "idem/narrowphase/types.h"

namespace idem::narrowphase {

struct PlaneWall {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  ///< unit, pointing into the particles' side
};

struct CylinderWall {
  double radius = 1.0;
  double centreX = 0.0, centreY = 0.0;  ///< axis parallel to z through (centreX, centreY)
};

ContactResult planeContact(const Body& particle, const PlaneWall& wall,
                           const Tolerances& tolerances = {});
ContactResult cylinderContact(const Body& particle, const CylinderWall& wall,
                              const Tolerances& tolerances = {});

/// Penetrating vertices of a polyhedron against a plane, summed as Hertz springs of the same
/// stiffness: U = sum_k 2/5 K d_k^{5/2}. `effectiveDepth` s = (sum d_k^{3/2})^{2/3} gives the
/// total force K s^{3/2}, and `loadCentre` (the d^{3/2}-weighted mean of the vertices) the
/// total moment: together they are -grad U exactly, a potential force, and a face resting on
/// the wall shares its load among its corners (fix wall/polyhedron).
struct VertexSpringSum {
  double effectiveDepth = 0.0;
  Vec3 loadCentre = Vec3::Zero();
  int vertices = 0;
  /// Depth of the deepest vertex, from the world-frame vertex as planeContact computes it (its
  /// status decides whether the wall acts at all).
  double deepestDepth = 0.0;
  /// sum_k d_k^{1/2}: the corners' Hertz stiffnesses K d_k^{1/2} summed, over K (their dashpots).
  double rootDepthSum = 0.0;
};
VertexSpringSum vertexSpringSum(const Body& particle, const PlaneWall& wall);

/// The plane contact of fix wall/polyhedron in one pass over the vertices: the status of
/// planeContact (Colliding when the deepest vertex is deeper than the touching tolerance) and
/// the corner springs of vertexSpringSum, with `overlap` = the effective depth s and
/// `contactPoint` = the load centre moved to the mid-plane (s / 2 beyond the wall). The normal
/// is the wall's; no cross-section is built (the spring sum needs none), so `contactArea` is 0
/// and the feature fields are not set.
ContactResult planeSpringContact(const Body& particle, const PlaneWall& wall,
                                 const Tolerances& tolerances = {});
/// planeSpringContact's result from springs already summed against `wall` (also the mesh
/// walls' merged facets, triangle_wall.h); `touching` is the absolute touching tolerance.
ContactResult springSumContact(const VertexSpringSum& springs, const PlaneWall& wall,
                               double touching);

}  // namespace idem::narrowphase
