// The contact patch of two overlapping convex polyhedra, for the twisting friction of a contact
// (idem/contact/twisting.h): the area over which the contact resists a relative spin.
//
// Each body's part beyond the overlap's mid-plane (the plane through the contact point normal to
// the contact normal) is cut by that plane; the patch area is the smaller of the two sections:
// the face of a cube on a larger face, the sliver of an edge on a face, a small triangle for a
// corner, 0 at touching. Unlike the clipped polygon of the contact point (contact_manifold.h),
// which exists only while the features are aligned within the feature angle, both sections
// change continuously with the poses, so the twisting limit has no jump when a face contact
// tilts into a vertex contact (with such a jump, rounding differences between 1 and 2 MPI ranks
// grew from 1e-17 to 1e-6 m in 500 steps of a settled bed).
#pragma once

#include <vector>

#include "idem/narrowphase/types.h"

namespace idem::narrowphase {

/// Area of body b's section by the plane through p normal to n, cut from b's side n . (x - p) < 0
/// (against a wall plane with n into the particles' side: the face of the penetrating part).
double sectionArea(const Body& b, const Vec3& p, const Vec3& n);

/// min(area of i's section beyond the mid-plane, area of j's): `point` on the mid-plane, `normal`
/// from j to i (ContactResult's contactPoint and normal).
double overlapPatchArea(const Body& i, const Body& j, const Vec3& point, const Vec3& normal);

/// Where the single force of a face-face or edge-face contact acts (contact_manifold.h): the
/// centroid of the incident body's cap, its part beyond the reference face's plane (through
/// reference[0], outward unit normal refNormal) inside the prism over the reference face (side
/// planes containing `normal`), projected on that plane. That is the centroid of the section
/// weighted by the local depth d(x): the resultant of a pressure proportional to d, as a
/// Winkler foundation or the volume-based contacts whose force acts at the centroid of the
/// overlap volume (Nassauer, Liedke & Kuna, Granular Matter 15, 2013). It moves continuously
/// and in proportion to a tilt theta, by J g / (A d) (J the section's second moment, g = grad d),
/// so a resting face has a rotational stiffness F J / (A d) and does not rock, whereas the
/// section's area centroid stays at the face's centre while the whole face penetrates and then
/// runs to the deep edge within a tilt of s_n / L. Returns false (centroid untouched) if the
/// cap has no depth-weighted area above rounding. `incident`: the incident body and its rotation.
bool capCentroid(const Body& incident, const Mat3& R, const std::vector<Vec3>& reference,
                 const Vec3& refNormal, const Vec3& normal, Vec3& centroid);

}  // namespace idem::narrowphase
