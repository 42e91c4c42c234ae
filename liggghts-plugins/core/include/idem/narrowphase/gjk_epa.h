// FAST narrow phase: GJK distance / intersection, then EPA penetration depth and normal, then
// the clipped contact manifold (contact_manifold.h) for the contact point and type.
//
// Algorithms.
//   * GJK: E. G. Gilbert, D. W. Johnson, S. S. Keerthi, "A fast procedure for computing the
//     distance between complex objects in three-dimensional space", IEEE J. Robotics and
//     Automation 4(2), 1988; in the form of G. van den Bergen, "Collision Detection in
//     Interactive 3D Environments", Morgan Kaufmann 2004 (ch. 4; and "Proximity queries and
//     penetration depth computation on 3D game objects", GDC 2001).
//     Deviation: the closest point of the simplex is found with the Voronoi-region tests of
//     C. Ericson, "Real-Time Collision Detection", 2005, sec. 5.1.5/5.1.6, instead of
//     Johnson's sub-algorithm; and besides the epsilon test |v|^2 - v.w <= eps |v|^2 a repeated
//     support pair (vertex indices of both bodies) terminates, which is exact for polytopes.
//   * EPA: G. van den Bergen, GDC 2001 / book sec. 4.3.8 (expanding polytope), with the
//     initial-simplex blow-up of libccd (danfis/libccd, ccd.c) when GJK stops on a face,
//     edge or vertex of the Minkowski difference (touching or very shallow contacts).
//     Deviation: the depth reported is re-evaluated from the two support functions along the
//     final normal, s_n = h_j(n) + h_i(-n), which is exact to rounding even for overlaps of
//     1e-12 of the size, where the EPA face distance itself carries plane-fit rounding.
//     When the result is Touching and GJK stopped within the tolerance of the origin, GJK's
//     closest-point direction is reported (EPA's face through the origin is then arbitrary).
//   * Facet tracking: a colliding pair caches EPA's final face and the polytope vertex
//     farthest behind it instead of GJK's simplex. Next step GJK finds the origin inside that
//     tetrahedron at once and EPA starts from it; when the penetrated face of A - B has not
//     changed, the first support query returns one of its vertices and EPA ends (as
//     van den Bergen 2004, sec. 4.3.8, suggests for coherent motion). The answer is EPA's
//     from any enclosing start: the closest face of A - B to the origin.
//
// Warm start: the caller keeps one SeparationCache per pair and passes it back each step; it
// holds the last normal, the last support vertices (hill-climbing hints) and the vertex pairs
// of the last GJK simplex, or of EPA's enclosing tetrahedron for a colliding pair (GJK
// restarts from them: any points of A - B are a valid start). With
// separatedEarlyOut, a cached direction that still separates the pair answers Separated
// after two support evaluations (the gap returned is then a LOWER bound of the distance).
#pragma once

#include <array>

#include "idem/narrowphase/types.h"

namespace idem::narrowphase {

/// Per-pair warm-start state of the FAST method (store it with the pair's contact history).
struct SeparationCache {
  Vec3 direction = Vec3::Zero();  ///< last normal (from j to i), world frame
  int hintI = 0;                  ///< last support vertex of body i (hill-climbing start)
  int hintJ = 0;                  ///< last support vertex of body j
  bool valid = false;
  /// Vertex pairs (of body i, of body j) of the last GJK simplex: GJK restarts from it, so
  /// that a lasting contact needs one or two support queries instead of five or six.
  std::array<std::array<int, 2>, 4> simplex{};
  int simplexSize = 0;
  /// Vertex indices up to this are kept (13 bits each, so that the state packs exactly into
  /// kSize doubles); a shape with more vertices simply does not keep its simplex.
  static constexpr int kMaxIndex = 8191;
  static constexpr int kSize = 6;  ///< doubles when flattened for LIGGGHTS history
  void toArray(double* out) const;
  static SeparationCache fromArray(const double* in);
};

struct FastOptions {
  Tolerances tolerances;
  int maxGjkIterations = 64;
  int maxEpaIterations = 128;
  /// Answer Separated from the cached direction when it still separates (see above).
  bool separatedEarlyOut = true;
  /// The contact point of edge-face and face-face contacts (contact_manifold.h).
  FacePoint facePoint = FacePoint::SectionCentroid;
};

/// FAST contact of body i and body j. Fills normal, overlap, witness points (the EPA / GJK
/// closest points), contact point and type (contact_manifold.h); updates `cache`.
ContactResult fastContact(const Body& i, const Body& j, SeparationCache& cache,
                          const FastOptions& options = {});

namespace detail {

/// The two posed bodies with their rotation matrices, and the support mapping of the
/// Minkowski difference A - B (A = body i, B = body j).
struct PosedPair {
  PosedPair(const Body& bi, const Body& bj)
      : i(bi), j(bj), Ri(rotationOf(bi)), Rj(rotationOf(bj)) {}
  const Body& i;
  const Body& j;
  Mat3 Ri, Rj;
};

/// A vertex of the Minkowski difference: w = a - b with a on body i, b on body j.
struct SupportPoint {
  Vec3 w = Vec3::Zero(), a = Vec3::Zero(), b = Vec3::Zero();
  int ia = -1, ib = -1;  ///< vertex indices (exact identity of the point for polytopes)
};

/// The point of A - B of vertex ia of body i and vertex ib of body j, at the current poses.
/// Inline, as minkowskiSupport: a SupportPoint returned from a call is written by scalar
/// stores and read back by the caller's vector loads, which wait for them (no forwarding).
inline SupportPoint minkowskiPoint(const PosedPair& pair, int ia, int ib) {
  SupportPoint s;
  s.ia = ia;
  s.ib = ib;
  s.a = vertexWorld(pair.i, pair.Ri, ia);
  s.b = vertexWorld(pair.j, pair.Rj, ib);
  s.w = s.a - s.b;
  return s;
}

/// Support point of A - B in direction d; hints are updated with the vertices found.
inline SupportPoint minkowskiSupport(const PosedPair& pair, const Vec3& d, int& hintI, int& hintJ) {
  hintI = supportIndexWorld(pair.i, pair.Ri, d, hintI);
  hintJ = supportIndexWorld(pair.j, pair.Rj, -d, hintJ);
  return minkowskiPoint(pair, hintI, hintJ);
}

struct Simplex {
  std::array<SupportPoint, 4> p;
  int size = 0;
};

enum class GjkOutcome { Separated, Intersecting, Indeterminate };

struct GjkResult {
  GjkOutcome outcome = GjkOutcome::Indeterminate;
  Simplex simplex;        ///< final simplex (contains or touches the origin when intersecting)
  Vec3 v = Vec3::Zero();  ///< closest point of the simplex to the origin (0 when it contains it)
  Vec3 pointI = Vec3::Zero(), pointJ = Vec3::Zero();  ///< closest points, pointI - pointJ = v
  int iterations = 0;
};

/// GJK from the initial direction (from j to i, need not be unit), or from `warm` (points of
/// A - B, e.g. last step's simplex re-evaluated at the new poses) when it is not empty.
/// `originTolerance` is the |v| below which the origin counts as reached (the pair then goes
/// to EPA).
GjkResult gjk(const PosedPair& pair, const Vec3& initialDirection, int& hintI, int& hintJ,
              double originTolerance, int maxIterations, const Simplex& warm = Simplex{});

/// The cache's last simplex (its vertex pairs) at the pair's current poses: GJK's warm start.
/// Empty if the cache holds none or an index does not fit the shapes.
Simplex cachedSimplex(const PosedPair& pair, const SeparationCache& cache);

struct EpaResult {
  bool converged = false;
  Vec3 normal = Vec3::UnitZ();  ///< unit, from j to i
  double depth = 0.0;           ///< EPA face distance (see the header comment)
  Vec3 pointI = Vec3::Zero(), pointJ = Vec3::Zero();  ///< pointJ - pointI = depth * normal
  int iterations = 0;
  /// Vertex pairs (of body i, of body j) of the final closest face and of the polytope vertex
  /// farthest behind it: a tetrahedron that encloses the origin, so that next step's GJK ends
  /// at once from it and EPA starts with this face (facet tracking: one support query when the
  /// penetrated face of A - B is unchanged).
  std::array<std::array<int, 2>, 4> enclosing{};
  /// When converged: the last support point, along the final face's normal (-normal), which
  /// ended the expansion; the hints then are its vertices. Its depth normal . (b - a) is the
  /// support-function depth s_n along `normal` (no second support query needed).
  SupportPoint support;
};

/// EPA seeded by a GJK simplex that contains or touches the origin.
EpaResult epa(const PosedPair& pair, const Simplex& simplex, int& hintI, int& hintJ, double scale,
              int maxIterations);

/// Facet tracking's shortcut: EPA straight from last step's enclosing tetrahedron (re-evaluated
/// at the current poses) when it still strictly encloses the origin (every face's plane at a
/// positive distance), which is GJK's first test of a warm start; false (and `result`
/// untouched) otherwise, and GJK decides.
bool epaFromEnclosing(const PosedPair& pair, const Simplex& tetrahedron, int& hintI, int& hintJ,
                      double scale, int maxIterations, EpaResult& result);

}  // namespace detail
}  // namespace idem::narrowphase
