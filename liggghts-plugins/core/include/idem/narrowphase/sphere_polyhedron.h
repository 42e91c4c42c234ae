// A sphere against a convex polyhedron: the exact closest point of the polyhedron to the
// sphere's centre (pair_style polyhedron/hertz/mindlin, mixed sphere and polyhedron types).
//
// The sphere is body i, the polyhedron body j (the conventions of types.h): `normal` points
// from the polyhedron to the sphere (the way the sphere must move to separate), s_n = r - d
// with d the distance of the centre c from the polyhedron (< 0 once it is inside, so
// s_n = r + depth of the centre), `witnessJ` the closest surface point q of the polyhedron,
// `witnessI` the sphere's deepest point c - r n, so witnessJ - witnessI = s_n n exactly, and
// the contact point their midpoint (the middle of the overlap along the normal, as
// sphere_contact.h puts it for two spheres).
//
//   * c outside: q is the closest point of the faces facing c (a convex body's closest point
//     lies on a face whose plane has c on its outer side); per face, the projection of c if it
//     falls inside the face, else the closest point of its edges. n = (c - q) / |c - q|. The
//     polyhedron's feature is the face, edge or vertex that holds q.
//   * c inside (or on the surface): the nearest face plane (for an interior point of a convex
//     body the distance to the surface is the smallest distance to a face plane), n its outward
//     normal, q the foot of c on it, feature Face.
// featureI is Vertex (a sphere is locally a point of the surface), so the type is
// vertex-vertex / vertex-edge / vertex-face after the polyhedron's feature. Cost O(edges of the
// faces facing c): no iteration, no tolerance in the geometry.
#pragma once

#include "idem/narrowphase/types.h"

namespace idem::narrowphase {

ContactResult spherePolyhedronContact(const Vec3& centre, double radius, const Body& polyhedron,
                                      const Tolerances& tolerances = {});

}  // namespace idem::narrowphase
