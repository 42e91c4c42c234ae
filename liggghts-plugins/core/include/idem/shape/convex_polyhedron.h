// Convex polyhedral particle shape: the irregular discrete element of the seed paper
// (Xiong et al., section 2.2.2), framework-free.
//
// Frames. A ConvexPolyhedron is stored in its BODY frame: the centroid is the origin and the
// axes are the principal axes of inertia, ordered so that I1 <= I2 <= I3 (x = axis of the
// smallest moment, i.e. the long axis of an elongated particle). The rigid map from the frame
// the caller gave the points in ("input frame") is kept:
//     x_body = rotation() * (x_input - inputCentroid()),
//     x_input = rotation().transpose() * x_body + inputCentroid().
// The orientation of a particle in the world (the seed paper's R, eq. 15) then maps body to
// world: x_world = R x_body + position.
#pragma once

#include <array>
#include <vector>

#include "idem/shape/mass_properties.h"

namespace idem::shape {

using Edge = std::array<int, 2>;  ///< vertex indices, first < second

/// A read-only run of indices (a row of a compressed adjacency table).
struct IndexRange {
  const int* first = nullptr;
  const int* last = nullptr;
  const int* begin() const { return first; }
  const int* end() const { return last; }
  int size() const { return static_cast<int>(last - first); }
};

/// Tolerances for building a polyhedron, RELATIVE to the diagonal D of the input points'
/// axis-aligned bounding box (so they do not depend on units: metres or millimetres).
struct Tolerances {
  /// Geometric tolerance as a fraction of D: points closer than this are duplicates, points
  /// within it of a plane are on it (coplanar input, merged hull faces, convexity check).
  /// 1e-9 suits double input; the STL reader uses 1e-6 because STL stores floats.
  double relative = 1e-9;
  /// Volumes below minRelativeVolume * D^3 are rejected as degenerate ("too small"); a
  /// 1000:1:1 needle is at the limit.
  double minRelativeVolume = 1e-6;
};

class ConvexPolyhedron {
 public:
  /// Convex hull of a point cloud. Throws std::invalid_argument naming the problem for:
  /// fewer than 4 points, non-finite coordinates, duplicate points, all points collinear or
  /// coplanar, and a hull volume below the relative threshold.
  static ConvexPolyhedron fromPoints(const std::vector<Vec3>& points,
                                     const Tolerances& tolerances = {});

  /// A polyhedron given as a face list (OFF/OBJ/STL). The faces must form a closed surface
  /// (every edge shared by exactly two faces) and be convex: every vertex must lie on the
  /// inner side of every face plane, within the tolerance; either orientation is accepted.
  /// Throws std::invalid_argument naming the offending face/vertex/edge otherwise (and for
  /// everything fromPoints rejects). The result is rebuilt as the hull of the vertices, so
  /// triangulated planar faces come back merged.
  static ConvexPolyhedron fromFaces(const std::vector<Vec3>& vertices,
                                    const std::vector<Face>& faces,
                                    const Tolerances& tolerances = {});

  // --- geometry, body frame ------------------------------------------------------------
  const std::vector<Vec3>& vertices() const { return vertices_; }
  /// Vertex loops, counter-clockwise seen from outside (right-hand rule gives the normal).
  const std::vector<Face>& faces() const { return faces_; }
  /// Each undirected edge once, sorted.
  const std::vector<Edge>& edges() const { return edges_; }
  /// Outward unit normals, one per face (Newell's method).
  const std::vector<Vec3>& faceNormals() const { return faceNormals_; }
  const std::vector<double>& faceAreas() const { return faceAreas_; }
  /// Vertices joined to vertex i by an edge.
  IndexRange neighbours(int i) const { return row(neighbours_, i); }
  /// Faces that have vertex i as a corner (the faces of its normal cone).
  IndexRange vertexFaces(int i) const { return row(vertexFaces_, i); }

  // --- mass properties --------------------------------------------------------------------
  double volume() const { return volume_; }
  double surfaceArea() const;
  double mass(double density) const { return density * volume_; }
  /// Principal moments I1 <= I2 <= I3 about the centroid for UNIT density [length^5].
  const Vec3& principalMoments() const { return principalMoments_; }
  /// Inertia tensor in the body frame (diagonal) for the given density: I_p of eq. 4.
  Mat3 inertiaTensor(double density = 1.0) const;
  /// Input -> body rotation (see the frame note at the top of this header).
  const Mat3& rotation() const { return rotation_; }
  /// Centroid of the input points' polyhedron in the input frame.
  const Vec3& inputCentroid() const { return inputCentroid_; }
  Vec3 toBody(const Vec3& inputPoint) const { return rotation_ * (inputPoint - inputCentroid_); }

  /// Radius of the smallest centroid-centred sphere containing the body (max |vertex|): the
  /// radius LIGGGHTS's atom_style sphere carries for neighbour search.
  double boundingRadius() const { return boundingRadius_; }
  /// Diameter of the sphere of equal volume, (6 V / pi)^(1/3): the seed paper's size basis
  /// (section 2.2.2, and L_p of eq. 10).
  double equivalentDiameter() const;

  /// The same shape scaled by `factor` about its centroid (volume * f^3, inertia * f^5).
  ConvexPolyhedron scaled(double factor) const;
  /// The same shape scaled so that equivalentDiameter() == diameter.
  ConvexPolyhedron scaledToEquivalentDiameter(double diameter) const;

  // --- support mapping (for the narrow phase) ---------------------------------------------
  /// Index of a vertex maximising direction . v (body frame). Hill-climbs over the edge
  /// graph from `startHint` (exact for a convex polyhedron: a local maximum of a linear
  /// function over its vertices is global); pass the previous answer to warm-start.
  int supportIndex(const Vec3& direction, int startHint = 0) const;
  /// Support point h(d) = argmax_v d.v (body frame).
  Vec3 support(const Vec3& direction) const { return vertices_[supportIndex(direction)]; }
  /// Face whose outward normal is most aligned with `direction` (largest n . d); ties go to
  /// the lower index.
  int supportingFaceIndex(const Vec3& direction) const;
  /// Vertices (body frame, counter-clockwise seen from outside) of supportingFaceIndex(d).
  std::vector<Vec3> supportingFace(const Vec3& direction) const;

 private:
  ConvexPolyhedron() = default;
  static ConvexPolyhedron fromHullOfValidPoints(const std::vector<Vec3>& points,
                                                const Tolerances& tolerances);

  std::vector<Vec3> vertices_;
  std::vector<Face> faces_;
  std::vector<Edge> edges_;
  std::vector<Vec3> faceNormals_;
  std::vector<double> faceAreas_;
  /// Per-vertex adjacency, compressed rows (offsets[i] .. offsets[i+1] in indices): the
  /// support hill-climb reads it for every query, so it is kept contiguous.
  struct Adjacency {
    std::vector<int> offsets{0};
    std::vector<int> indices;
  };
  static IndexRange row(const Adjacency& a, int i) {
    return {a.indices.data() + a.offsets[i], a.indices.data() + a.offsets[i + 1]};
  }
  Adjacency neighbours_;
  Adjacency vertexFaces_;
  double volume_ = 0.0;
  Vec3 principalMoments_ = Vec3::Zero();
  Mat3 rotation_ = Mat3::Identity();
  Vec3 inputCentroid_ = Vec3::Zero();
  double boundingRadius_ = 0.0;
};

// Inline: the narrow phase calls it a dozen times per contact and step.
inline int ConvexPolyhedron::supportIndex(const Vec3& direction, int startHint) const {
  int best = (startHint >= 0 && startHint < static_cast<int>(vertices_.size())) ? startHint : 0;
  double value = direction.dot(vertices_[best]);
  for (bool moved = true; moved;) {
    moved = false;
    for (int n : neighbours(best)) {
      const double s = direction.dot(vertices_[n]);
      if (s > value) {
        value = s;
        best = n;
        moved = true;
      }
    }
  }
  return best;
}

/// Equivalent-volume sphere diameter of a volume, (6 V / pi)^(1/3).
double equivalentDiameter(double volume);

}  // namespace idem::shape
