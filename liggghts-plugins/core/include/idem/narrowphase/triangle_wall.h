// A convex polyhedron against one triangle of a wall mesh (fix wall/polyhedron mesh ...).
//
// A mesh wall acts like the plane wall (walls.h) wherever it is flat, and like a convex body
// where it has an edge or a corner that sticks out:
//   * Face part: the penetrating corners of the polyhedron are Hertz springs, exactly as on a
//     plane (vertexSpringSum), each corner counted by the one triangle whose REGION holds it.
//     The region of a triangle is bounded by one side plane per edge: at a boundary edge the
//     plane through the edge perpendicular to the triangle; at an edge shared with a neighbour
//     the bisector plane of the two triangles (through the edge). The bisector regions of
//     adjacent triangles partition space (each corner belongs to the nearer surface), so on a
//     flat mesh the parts of its triangles add up to exactly the plane's springs ("one wall,
//     not two"), and at a crease each corner is pressed by one facet only, continuously as the
//     crease flattens. The parts of coplanar triangles are merged into one contact
//     (mergeSprings + springContact).
//   * Feature part: where the mesh ends or is convex (LIGGGHTS's active edges and corners, each
//     active on exactly one of the triangles that share it), the exact penetration of the
//     polyhedron and the triangle by the separating-axis theorem: the axes are the triangle's
//     normal, the polyhedron's face normals and the cross products of their edges; the axis of
//     least overlap is the minimum translation (exact for two convex polytopes). When that axis
//     leaves the triangle through an active edge or corner, the contact is a single Hertz
//     contact of that depth (a triangle edge into a face of the grain, a corner into a face, or
//     edge against edge), acting at the penetrating part of the triangle's feature moved to the
//     mid-depth; otherwise the triangle contributes its face part.
// Sign convention as types.h: the normal points from the wall (body j) into the particle.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "idem/narrowphase/types.h"
#include "idem/narrowphase/walls.h"

namespace idem::narrowphase {

/// One mesh triangle in the world frame, with what the mesh knows about its edges.
/// Edge k runs from node k to node k+1 (mod 3); corner k is node k.
struct WallTriangle {
  std::array<Vec3, 3> node;
  Vec3 normal = Vec3::UnitZ();  ///< unit, either orientation (the wall acts from both sides)
  /// Each edge's side plane (setSidePlanes): unit normal into the triangle's region, and a point
  /// on it (the edge's lexicographically smaller end, so that two triangles sharing the edge
  /// evaluate exactly opposite heights and no point near it is counted twice or lost).
  std::array<Vec3, 3> sideNormal;
  std::array<Vec3, 3> sidePoint;
  /// Of two triangles sharing an edge, the one that counts a corner lying exactly on their
  /// common side plane (ties are measure-zero but happen in aligned test scenes).
  std::array<bool, 3> ownsEdge{{true, true, true}};
  /// Each edge's normal x edge vector, towards the opposite node, and -1e-9 |edge|^2: whether
  /// a point of the plane lies on the triangle, up to rounding (setSidePlanes).
  std::array<Vec3, 3> edgeInward;
  std::array<double, 3> edgeTolerance{{0.0, 0.0, 0.0}};
  /// Boundary or convex-crease edges and corners where a feature contact may start (LIGGGHTS's
  /// edgeActive / cornerActive: one triangle per shared edge or corner).
  std::array<bool, 3> edgeActive{{false, false, false}};
  std::array<bool, 3> cornerActive{{false, false, false}};
};

/// Unit normal of the triangle (node 0, 1, 2 counter-clockwise), or nullopt if degenerate:
/// area below `relativeArea` times the square of its longest edge.
std::optional<Vec3> triangleNormal(const std::array<Vec3, 3>& node, double relativeArea = 1e-10);

/// Sets the side planes (and edgeInward) of t from its nodes and normal: for edge k, the plane through the edge
/// perpendicular to the triangle (boundary, neighbourNormal[k] empty), or the bisector of the
/// triangle's plane and its neighbour's across the edge (either orientation of the neighbour's
/// normal; pass the neighbour's own `normal` so that both compute the same plane).
void setSidePlanes(WallTriangle& t, const std::array<std::optional<Vec3>, 3>& neighbourNormal);

/// Whether point x lies in the region of triangle t (on the inner side of its side planes; on a
/// side plane only for an edge the triangle owns).
bool inRegion(const WallTriangle& t, const Vec3& x);

/// The corners of the particle below the triangle's plane (on the side away from the particle's
/// centre) and in its region, as Hertz springs (walls.h): sums of d^{3/2} and d^{3/2} x. And
/// the rim crossings: where the mesh ends (a rim: a boundary edge, active, its side plane
/// perpendicular to the triangle), each edge of the particle that crosses the rim's side plane
/// below the plane is a spring there, of the edge's depth at the crossing. They are the corners
/// of the part of the particle's footprint that lies on the mesh, so that a face resting across
/// a strip narrower than itself (a bar of a filter plate, with the face's corners over the holes
/// on either side) is carried, and a face overhanging a rim is carried to the rim. A corner that
/// leaves over a rim hands its spring to the crossings of its edges: continuously when one of
/// them crosses, with a step of one spring per further edge. (The mesh's own corners under a
/// face are not springs: at the reflex corners of a hole they do not widen the support.)
struct SpringPart {
  Vec3 normal = Vec3::UnitZ();  ///< the triangle's normal, oriented towards the particle
  Vec3 planePoint = Vec3::Zero();
  double weight = 0.0;                ///< sum of d_k^{3/2}
  Vec3 weightedPoint = Vec3::Zero();  ///< sum of d_k^{3/2} x_k (relative to the particle centre)
  int vertices = 0;
  double deepestDepth = 0.0;  ///< of the corners in the region (0 if none)
};
SpringPart triangleSprings(const Body& particle, const Mat3& R, const WallTriangle& t);
/// The same from the particle's corners relative to its centre, R v_k (cornerArms), computed
/// once for all the triangles a particle meets.
SpringPart triangleSprings(const Body& particle, const std::vector<Vec3>& arms,
                           const WallTriangle& t);
void cornerArms(const Body& particle, const Mat3& R, std::vector<Vec3>& arms);

/// The springs of one plane of a mesh (a flat facet), gathered triangle by triangle: the corners'
/// depths below the plane are computed once, and a corner that one triangle's region holds is
/// not tested against the others (the regions partition the plane's neighbourhood). The sum is
/// that of triangleSprings over the triangles (unit test), at a fraction of the cost.
struct FacetSprings {
  SpringPart sum;
  std::vector<double> depth;  ///< per corner, > 0 below the plane
  std::vector<int> open;      ///< the penetrating corners no triangle has taken yet
  int penetrating = 0;        ///< corners below the plane
};
/// Starts `f` on the plane of triangle t (oriented towards the particle).
void beginFacet(FacetSprings& f, const Body& particle, const std::vector<Vec3>& arms,
                const WallTriangle& t);
/// Whether t lies in f's plane: its normal within cos(angle) and its nodes within `distance`.
bool onFacetPlane(const FacetSprings& f, const WallTriangle& t, double cosAngle, double distance);
/// Adds the open corners that lie in t's region, and t's rim crossings, to f's springs; returns
/// how many springs.
int addTriangle(FacetSprings& f, const Body& particle, const std::vector<Vec3>& arms,
                const WallTriangle& t);

/// Whether triangle b lies in a's plane: normals within cos(angle) (either orientation) and
/// b's nodes within `distance` of a's plane.
bool coplanar(const WallTriangle& a, const WallTriangle& b, double cosAngle, double distance);

/// Sum of the spring parts of coplanar triangles (same oriented normal and plane).
SpringPart mergeSprings(const std::vector<SpringPart>& parts);

/// The wall contact of the merged springs: as planeSpringContact on their plane.
ContactResult springContact(const Body& particle, const SpringPart& springs,
                            const Tolerances& tolerances = {});

/// The feature part: the separating-axis contact of the particle with an active edge or corner
/// of the triangle; nullopt when the axis of least overlap is the triangle's face or leaves
/// through an inactive feature (the face part applies), Separated when they do not overlap
/// (then normal and overlap are of the first separating axis found, not the least).
/// `featureI/J`, `type` are set (the triangle's feature is Edge or Vertex).
std::optional<ContactResult> triangleFeatureContact(const Body& particle, const Mat3& R,
                                                    const WallTriangle& t,
                                                    const Tolerances& tolerances = {});

/// Whether the particle's bounding sphere reaches an active edge or corner of the triangle
/// (cheap test before triangleFeatureContact).
bool reachesActiveFeature(const Body& particle, const WallTriangle& t);

/// Whether triangleFeatureContact can give an edge or corner contact: false when the particle's
/// penetrating part (below t's plane; none: false) projects outside one of t's edges (the
/// particle meets the plane within that projection: it misses t), or farther than its depth d
/// from every active edge and corner of t, on the triangle's side of each active edge.
/// Then a translation shorter than d cannot carry the particle off the triangle through an
/// active feature (the particle's sections between its lowest point and the plane lie within
/// that projection), so the least translation is the normal's or leaves through an inactive
/// feature: the face part applies. A cheap test (corners and edges of the particle once) before
/// the separating-axis test for a grain that rests on a mesh near its rims; `arms` as
/// cornerArms.
bool featureContactPossible(const Body& particle, const std::vector<Vec3>& arms,
                            const WallTriangle& t);

/// Distance from x to the triangle (to its closest point).
double distanceToTriangle(const WallTriangle& t, const Vec3& x);

/// Whether a sphere (centre c, radius r) can meet the triangle in sphereTriangleFrame after the
/// two have moved apart by at most `slack` (a candidate test at a neighbour-list build): within
/// r + slack of the triangle and, when `fixedRegions` (a mesh that does not move: the side
/// planes stay), with the centre within slack of the triangle's region or an active edge or
/// corner within r + slack. Conservative: false only for pairs that cannot touch.
bool sphereMayMeet(const WallTriangle& t, const Vec3& c, double r, double slack,
                   bool fixedRegions);

/// Whether the triangle's region is the prism over it: every side plane perpendicular to the
/// triangle (boundary edges, and edges shared with a coplanar neighbour), up to rounding.
bool regionIsPrism(const WallTriangle& t);

/// Whether a convex particle (centre c, bounding radius r) can press a corner into the
/// triangle's region or meet one of its active features after the two have moved apart by at
/// most `slack` (a candidate test at a neighbour-list build). A corner below the triangle's
/// plane in a prism region lies over the triangle, so the bounding sphere then meets the
/// triangle: a prism region of a mesh that does not move (`fixedRegions`) is kept only within
/// r + slack of the triangle; every other triangle is kept (a crease's region reaches beyond
/// its triangle). Conservative: false only for pairs that cannot touch.
bool polyhedronMayMeet(const WallTriangle& t, const Vec3& c, double r, double slack,
                       bool fixedRegions);

/// Where a sphere (centre c, radius r) meets the triangle, as the wall point and the normal
/// towards the centre: the face when the foot of the perpendicular from c lies in the
/// triangle's region, else the closest point of an active edge or corner; nullopt if none of
/// them is within r.
std::optional<PlaneWall> sphereTriangleFrame(const Vec3& c, double r, const WallTriangle& t);

}  // namespace idem::narrowphase
