// Value types shared by every narrow-phase method (FAST = GJK/EPA, EXACT = overlap volume) and
// the walls: body reference + pose, the result, the contact type of the seed paper's Fig. 5c.
//
// SIGN CONVENTION (the same as idem/contact/hertz_mindlin.h):
//   * `normal` is the unit vector pointing FROM BODY j TO BODY i (the direction in which i
//     must move to separate);
//   * `overlap` s_n > 0 when the bodies interpenetrate, s_n < 0 is a gap (when known);
//   * `witnessI` lies on (the surface of) body i, `witnessJ` on body j; when penetrating,
//     witnessJ - witnessI = s_n * normal for the FAST method (the penetration vector).
// Every point and vector is in the WORLD frame.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>

#include "idem/shape/convex_polyhedron.h"

namespace idem::narrowphase {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

/// Rigid placement of a body: x_world = orientation * x_body + position.
struct Pose {
  Vec3 position = Vec3::Zero();
  Quat orientation = Quat::Identity();
};

/// A shape (body frame, not owned) with its pose. Cheap to copy.
struct Body {
  const shape::ConvexPolyhedron* shape = nullptr;
  Pose pose;
  /// The rotation matrix of `pose.orientation` (rotationOf's value), when the caller keeps one
  /// per body and step for all of the body's pairs; not owned. Null: computed per query.
  const Eigen::Matrix3d* rotation = nullptr;
};

/// Outcome of a query. Touching means |s_n| is within the touching tolerance: the status is
/// well defined there (the law sees s_n ~ 0, i.e. no force), never NaN.
enum class ContactStatus {
  Separated,     ///< a positive gap (s_n < -tolerance), or no overlap volume (EXACT)
  Touching,      ///< |s_n| <= tolerance
  Colliding,     ///< s_n > tolerance
  Indeterminate  ///< the algorithm did not converge in its iteration budget; fields are best effort
};

/// Dimension of the supporting feature of one body along the contact normal.
enum class Feature { Vertex = 0, Edge = 1, Face = 2 };

/// The seed paper's six contact types (section 2.2.2, Fig. 5c). Walls are faces.
enum class ContactType { None, VertexVertex, VertexEdge, VertexFace, EdgeEdge, EdgeFace, FaceFace };

/// The unordered pair of feature dimensions (Fig. 5c does not distinguish i from j).
ContactType contactTypeOf(Feature i, Feature j);
const char* contactTypeName(ContactType type);

/// Narrow-phase methods, selected at run time.
enum class Method {
  Fast,  ///< GJK distance + EPA penetration depth, clipped contact manifold (gjk_epa.h)
  Exact  ///< intersection polyhedron: volume, centroid, area-weighted normal (exact_overlap.h)
};
/// "fast" / "gjk" -> Fast, "exact" / "volume" -> Exact; throws std::invalid_argument listing them.
Method methodFromName(const char* name);

/// Result of every query (pair or wall), same type for every method.
struct ContactResult {
  ContactStatus status = ContactStatus::Separated;
  Vec3 normal = Vec3::UnitZ();       ///< unit, from j to i
  double overlap = 0.0;              ///< s_n (> 0 penetrating; < 0 a gap; 0 when unknown)
  Vec3 contactPoint = Vec3::Zero();  ///< where the force acts (world)
  Vec3 witnessI = Vec3::Zero();      ///< on body i
  Vec3 witnessJ = Vec3::Zero();      ///< on body j
  Feature featureI = Feature::Vertex;
  Feature featureJ = Feature::Vertex;
  ContactType type = ContactType::None;
  double overlapVolume = 0.0;  ///< EXACT only (0 otherwise)
  double contactArea =
      0.0;             ///< EXACT: |vector area of the contact surface|; FAST: clipped polygon area
  int iterations = 0;  ///< GJK + EPA iterations, or clipping planes used

  bool colliding() const { return status == ContactStatus::Colliding; }
};

/// Where the single force of an edge-face or face-face contact acts (contact_manifold.h).
enum class FacePoint {
  SectionCentroid,  ///< the area centroid of the clipped section (the default)
  DepthWeighted     ///< the depth-weighted centroid of the overlap (capCentroid, contact_patch.h)
};

/// Tolerances, all RELATIVE to the length scale of the pair (the smaller bounding radius).
struct Tolerances {
  /// |s_n| below touching * scale is Touching. 1e-14 sits below the 1e-12 overlaps the
  /// tests resolve and above the ~1e-15 rounding of the support differences.
  double touching = 1e-14;
  /// A face (edge) is the supporting feature when its normal is within this angle [rad] of
  /// the contact normal (its direction within this angle of perpendicular). Only the contact
  /// TYPE and the choice of contact-point rule depend on it.
  double featureAngle = 1e-3;
};

// --- world-frame support mapping of a posed shape (Jolt's TransformedConvexObject) -------

inline Mat3 rotationOf(const Quat& orientation) {
  return orientation.normalized().toRotationMatrix();
}
inline Mat3 rotationOf(const Body& b) { return b.rotation ? *b.rotation : rotationOf(b.pose.orientation); }

/// Index of the vertex of body b maximising d . x (d in the world frame), warm-started.
inline int supportIndexWorld(const Body& b, const Mat3& rotation, const Vec3& d, int hint = 0) {
  return b.shape->supportIndex(rotation.transpose() * d, hint);
}
inline Vec3 vertexWorld(const Body& b, const Mat3& rotation, int index) {
  return rotation * b.shape->vertices()[index] + b.pose.position;
}

/// The body with its position taken relative to `origin`. The pair algorithms work about the
/// pair's midpoint so that rounding is relative to the particle size, not the domain size.
inline Body shifted(const Body& b, const Vec3& origin) {
  Body c = b;
  c.pose.position -= origin;
  return c;
}

/// The length scale used for the relative tolerances of a pair.
inline double pairScale(const Body& i, const Body& j) {
  return std::min(i.shape->boundingRadius(), j.shape->boundingRadius());
}

}  // namespace idem::narrowphase
