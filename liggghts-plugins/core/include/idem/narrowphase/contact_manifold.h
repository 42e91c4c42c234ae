// Contact features, contact type (seed paper Fig. 5c) and the clipped contact point.
//
// Feature of a body along a direction d (pointing from the body towards the other one):
//   * Face   if a face touching the support vertex has its outward normal within
//            `featureAngle` of d;
//   * Edge   else if an edge at the support vertex is within `featureAngle` of perpendicular
//            to d;
//   * Vertex otherwise.
// The contact type is the unordered pair of the two feature dimensions (contactTypeOf).
// Note: along the PENETRATION normal (EPA's minimum translation), a vertex sinking into a
// vertex or an edge is resolved along a face normal of one of the bodies (the minimum over
// the normal cones lies on their boundary), so vertex-vertex and vertex-edge are reported
// at touching (s_n within the tolerance, closest-feature normal) and become vertex-face /
// edge-edge / edge-face as soon as the bodies overlap. The EXACT method classifies along its
// own (area-weighted) normal and behaves likewise.
//
// Contact point (FAST method). A contact with a vertex feature (vertex-face, and the
// vertex-vertex / vertex-edge of touching) and edge-edge use the midpoint of the witness
// points: the force then acts on the line through the support points, the gradient of
// s_n = h_j(n) + h_i(-n) with respect to both poses, so that the Hertz force (eqs. 5-6) is
// -grad of U = 2/5 K s_n^{5/2} and an elastic collision keeps its energy (unit test
// NarrowPhaseFast.VertexAndEdgeContactsActOnTheGradientOfTheDepth). Not the section centroid
// below: for vertex-face it lies up to 0.2 L off that line, and one elastic collision then
// gains or loses up to 12 % of its energy (validation/stability, finding 1).
// Edge-face and face-face (features within `featureAngle`, where s_n has a kink and the
// gradient jumps between corners): the body whose face normal is best aligned with the contact
// normal gives the REFERENCE face. The other (INCIDENT) body is cut by the reference plane:
// its cross-section (the polygon where its edges cross that plane) is the face of the
// penetrating part that lies on the reference plane; it is clipped against the side planes of
// the reference face, which contain the contact normal (Sutherland & Hodgman, "Reentrant
// polygon clipping", CACM 17(1) 1974: i.e. clipping in the contact plane); its area is the
// contact area. The contact point is its area centroid (FacePoint::SectionCentroid, the
// default) or the depth-weighted centroid of the overlap (FacePoint::DepthWeighted: the incident
// body's cap beyond the reference plane inside the reference face's prism, capCentroid,
// contact_patch.h), moved along the normal to the mid-plane of the overlap. For parallel faces
// both are the centroid of the overlap polygon of the two faces; for an edge on a face, the
// middle of the clipped edge; the depth-weighted one moves in proportion to a tilt (a resting
// face contact has a rotational stiffness and does not rock). Box2D / Bullet /
// Jolt clip the incident FACE instead and keep several points; we keep one point (the law is
// a single-point Hertz law) and cut the incident BODY, so that an edge sinking into a face
// gives a section centred on it rather than biased towards one of its adjacent faces. A
// section without area (touching, s_n ~ 0) falls back to the mean of the incident vertices
// within s_n of the reference plane. The clipped area (`contactArea`) is returned for
// edge-face and face-face contacts; a contact with a vertex feature does not build the polygon
// (its point is on the witness line) and reports area 0. Witness points: for edge-edge the
// closest points of the two edges, for vertex-face the vertex and its projection on the face.
#pragma once

#include <vector>

#include "idem/narrowphase/types.h"

namespace idem::narrowphase {

/// Supporting feature of body b along the world direction d (unit).
struct FeatureInfo {
  Feature kind = Feature::Vertex;
  int vertex = 0;          ///< support vertex (body index)
  int face = -1;           ///< face at the support vertex most aligned with d
  double faceCosine = -1;  ///< n_face . d
};
/// `hintIsSupport`: the caller knows `hint` is a support vertex along exactly d (the narrow
/// phase's last query was along it), so the hill-climb is skipped; the answer is the same.
FeatureInfo supportingFeature(const Body& b, const Mat3& rotation, const Vec3& d,
                              double featureAngle, int hint = 0, bool hintIsSupport = false);

/// The contact point rule above. `normal` from j to i; `overlap` s_n; witness points as in
/// ContactResult. Returns the point and the area of the penetrating overlap polygon.
/// `hintI`, `hintJ`: vertices near the supports of i along -normal and of j along normal (the
/// hill-climb starts there; any vertex gives the same answer); `hintsAreSupports`: they are
/// the supports along exactly -normal and normal (see supportingFeature).
struct ManifoldPoint {
  Vec3 point = Vec3::Zero();
  double area = 0.0;
  Feature featureI = Feature::Vertex;
  Feature featureJ = Feature::Vertex;
};
ManifoldPoint clippedContactPoint(const Body& i, const Mat3& Ri, const Body& j, const Mat3& Rj,
                                  const Vec3& normal, const Vec3& witnessI, const Vec3& witnessJ,
                                  const Tolerances& tolerances, int hintI = 0, int hintJ = 0,
                                  bool hintsAreSupports = false,
                                  FacePoint facePoint = FacePoint::SectionCentroid);

// --- planar polygon helpers (world frame, reusable by the walls) --------------------------

/// Section of body b by the plane through p with unit normal n: the convex loop where its
/// edges cross the plane (from the side n . (x - p) < 0). `hint`: a vertex near the lowest.
std::vector<Vec3> crossSection(const Body& b, const Mat3& R, const Vec3& p, const Vec3& n,
                               int hint = 0);
/// Sutherland–Hodgman: the part of a planar polygon with (x - p) . m >= 0.
std::vector<Vec3> clipPolygonByPlane(const std::vector<Vec3>& polygon, const Vec3& p,
                                     const Vec3& m);
/// The same into `out` (cleared first; its storage is reused: no allocation in a loop).
void clipPolygonByPlane(const std::vector<Vec3>& polygon, const Vec3& p, const Vec3& m,
                        std::vector<Vec3>& out);
/// Area centroid of a planar polygon (fan triangulation); falls back to the vertex mean when
/// the area is zero. `area` receives |vector area|.
Vec3 polygonCentroid(const std::vector<Vec3>& polygon, double& area);

}  // namespace idem::narrowphase
