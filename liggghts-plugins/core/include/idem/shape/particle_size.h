// Particle size of a polyhedron: the seed paper's procedure (section 2.2.2, Fig. 3) and an
// independent square-sieve size (the definition that procedure is meant to evaluate).
//
// How the two differ. The paper DEFINES the size as "the side of the smallest square channel
// the particle can pass through" (Fig. 3a) and then EVALUATES it with a 4-step recipe
// (Fig. 3b-d): principal axis = farthest vertex pair; for every edge, the slab between the
// planes perpendicular to that axis through the edge's endpoints; project the vertices in the
// slab onto one plane; the largest distance from the edge endpoint is a candidate; size = max
// of the candidates. The recipe measures the largest chord of the particle across its
// principal (longest) axis, i.e. it fixes the passing direction to the longest axis and takes
// a DIAMETER of the cross-section, not the side of an enclosing square. It therefore agrees
// with the sieve size for a sphere (both = d), but not in general: for a cube of side a the
// recipe gives 2 sqrt(6)/3 a ~ 1.633 a (the hexagonal section across the body diagonal) while
// the cube passes a square channel of side a. paperParticleSize reproduces the paper;
// squareSieveSize computes the definition.
#pragma once

#include "idem/shape/convex_polyhedron.h"

namespace idem::shape {

/// The seed paper's polyhedral particle size, steps 1-4 of section 2.2.2 / Fig. 3b-d.
///
/// Where the text leaves a choice, this implementation:
///  * breaks ties of the farthest vertex pair by the lowest vertex indices;
///  * includes a vertex in a slab when it lies between the planes within 1e-12 of the
///    particle's diameter (so vertices exactly on a plane count, e.g. for an edge
///    perpendicular to the axis the slab is that one plane);
///  * "projected onto one of the planes ... distance from the edge endpoint": evaluates both
///    planes (each measured from the endpoint lying on it) and keeps the larger, so the result
///    does not depend on the order in which an edge's endpoints are stored.
double paperParticleSize(const ConvexPolyhedron& polyhedron);

/// Options of the search over passing directions in squareSieve.
struct SieveOptions {
  int latticeDirections = 2000;    ///< Fibonacci-lattice directions on the half sphere
  int refineStarts = 6;            ///< best distinct candidates refined by pattern search
  double angularTolerance = 1e-9;  ///< final step of the pattern search [rad]
  /// Face normals and edge directions are candidates only while faces + edges <= this (a
  /// many-cornered, nearly round body has too many, and the lattice serves it as well).
  int maxFeatureDirections = 1000;
};

/// A square channel the particle passes, and how.
struct SieveResult {
  double size = 0.0;                ///< side of the square channel
  Vec3 direction = Vec3::Zero();    ///< channel axis (body frame, unit)
  Vec3 squareAxisU = Vec3::Zero();  ///< one side direction of the square (body frame, unit)
  Vec3 squareAxisV = Vec3::Zero();  ///< the other side direction, = direction x squareAxisU
};

/// Side of the smallest square channel (an infinitely long square tube) the particle can
/// pass through: min over channel directions d of the minimal enclosing square of the
/// particle's projection along d (a convex body moves through a prism iff its projection
/// along the prism axis fits in the cross-section). Inner problem (in-plane rotation): exact,
/// minimalEnclosingSquare. Outer problem (direction on the half sphere): candidates = face
/// normals, edge directions, body axes and a Fibonacci lattice, the best few refined by a
/// compass search; the returned size is always achieved by the returned square (an upper
/// bound that is exact when the optimum lies on a candidate, as for boxes), not a proof of
/// global minimality.
SieveResult squareSieve(const ConvexPolyhedron& polyhedron, const SieveOptions& options = {});

/// squareSieve(...).size
double squareSieveSize(const ConvexPolyhedron& polyhedron, const SieveOptions& options = {});

/// Side of the minimal enclosing square of the projection of the body along `direction`.
double squareChannelSide(const ConvexPolyhedron& polyhedron, const Vec3& direction);

}  // namespace idem::shape
