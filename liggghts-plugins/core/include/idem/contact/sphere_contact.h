// Contact kinematics of spheres (with each other and with walls): the geometry layer that
// feeds the contact laws. Same sign convention as hertz_mindlin.h (normal from j to i).
#pragma once

#include <cmath>
#include <limits>

#include "idem/contact/hertz_mindlin.h"

namespace idem::contact {

/// State of one rigid body at a contact, as the geometry layer needs it.
struct BodyState {
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 angularVelocity = Vec3::Zero();
  double mass = 0.0;
};

/// A contact ready for a law: kinematics plus the lever arms (contact point - centre) and the
/// area of the overlap polygon where the geometry knows one (0: a point-like contact).
/// The sphere geometry below fills the caller's Contact in place and says whether the bodies
/// touch: a returned Contact copied into the caller's moves in 16-byte pieces that straddle its
/// 24-byte vectors, and each such load then waits for the two stores that wrote it (no store
/// forwarding; validation/benchmark-spheres/README.md, fifth round).
struct Contact {
  ContactKinematics kinematics;
  Vec3 leverI = Vec3::Zero();
  Vec3 leverJ = Vec3::Zero();
  double patchArea = 0.0;
};

/// Sphere i against sphere j; false when they do not overlap. The contact point is the
/// middle of the overlap (radius - overlap/2 from each centre), as in LIGGGHTS.
/// Equivalent radius by eq. 10 with L = 2r, effective mass by eq. 9.
inline bool sphereSphereContact(const BodyState& i, double radiusI, const BodyState& j,
                                double radiusJ, Contact& c) {
  const Vec3 d = i.position - j.position;
  const double radiusSum = radiusI + radiusJ;
  const double distSq = d.squaredNorm();
  if (distSq >= radiusSum * radiusSum || distSq == 0.0) return false;
  const double dist = std::sqrt(distSq);
  ContactKinematics& k = c.kinematics;
  k.normal = d * (1.0 / dist);
  k.overlap = radiusSum - dist;
  c.leverI = -(radiusI - 0.5 * k.overlap) * k.normal;
  c.leverJ = (radiusJ - 0.5 * k.overlap) * k.normal;
  c.patchArea = 0.0;
  k.relativeVelocity = (i.velocity + i.angularVelocity.cross(c.leverI)) -
                       (j.velocity + j.angularVelocity.cross(c.leverJ));
  k.equivalentRadius = equivalentRadius(2.0 * radiusI, 2.0 * radiusJ);
  k.effectiveMass = effectiveMass(i.mass, j.mass);
  k.twistRate = 0.0;
  k.dashpotStiffnessRatio = 1.0;
  return true;
}

/// Sphere i against a flat wall surface through `wallPoint` with unit `wallNormal` pointing
/// towards the sphere's side; the wall translates with `wallVelocity`. The wall is rigid with
/// infinite mass and diameter (eqs. 9-10 give m* = m_i, R* = r_i). False when they do not
/// overlap.
inline bool sphereWallContact(const BodyState& i, double radiusI, const Vec3& wallPoint,
                              const Vec3& wallNormal, const Vec3& wallVelocity, Contact& c) {
  const double gap = (i.position - wallPoint).dot(wallNormal);
  const double overlap = radiusI - gap;
  if (overlap <= 0.0) return false;
  ContactKinematics& k = c.kinematics;
  k.normal = wallNormal;
  k.overlap = overlap;
  c.leverI = -(radiusI - 0.5 * overlap) * wallNormal;
  c.leverJ = Vec3::Zero();
  c.patchArea = 0.0;
  k.relativeVelocity = i.velocity + i.angularVelocity.cross(c.leverI) - wallVelocity;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  k.equivalentRadius = equivalentRadius(2.0 * radiusI, kInf);
  k.effectiveMass = effectiveMass(i.mass, kInf);
  k.twistRate = 0.0;
  k.dashpotStiffnessRatio = 1.0;
  return true;
}

}  // namespace idem::contact
