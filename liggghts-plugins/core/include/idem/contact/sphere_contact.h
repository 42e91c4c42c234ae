// Contact kinematics of spheres (with each other and with walls): the geometry layer that
// feeds the contact laws. Same sign convention as hertz_mindlin.h (normal from j to i).
#pragma once

#include <cmath>
#include <optional>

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
struct Contact {
  ContactKinematics kinematics;
  Vec3 leverI = Vec3::Zero();
  Vec3 leverJ = Vec3::Zero();
  double patchArea = 0.0;
};

/// Sphere i against sphere j; nothing when they do not overlap. The contact point is the
/// middle of the overlap (radius - overlap/2 from each centre), as in LIGGGHTS.
/// Equivalent radius by eq. 10 with L = 2r, effective mass by eq. 9.
inline std::optional<Contact> sphereSphereContact(const BodyState& i, double radiusI, const BodyState& j,
                                           double radiusJ) {
  const Vec3 d = i.position - j.position;
  const double radiusSum = radiusI + radiusJ;
  const double distSq = d.squaredNorm();
  if (distSq >= radiusSum * radiusSum || distSq == 0.0) return std::nullopt;
  const double dist = std::sqrt(distSq);
  Contact c;
  ContactKinematics& k = c.kinematics;
  k.normal = d * (1.0 / dist);
  k.overlap = radiusSum - dist;
  c.leverI = -(radiusI - 0.5 * k.overlap) * k.normal;
  c.leverJ = (radiusJ - 0.5 * k.overlap) * k.normal;
  k.relativeVelocity = (i.velocity + i.angularVelocity.cross(c.leverI)) -
                       (j.velocity + j.angularVelocity.cross(c.leverJ));
  k.equivalentRadius = equivalentRadius(2.0 * radiusI, 2.0 * radiusJ);
  k.effectiveMass = effectiveMass(i.mass, j.mass);
  return c;
}


/// Sphere i against a flat wall surface through `wallPoint` with unit `wallNormal` pointing
/// towards the sphere's side; the wall translates with `wallVelocity`. The wall is rigid with
/// infinite mass and diameter (eqs. 9-10 give m* = m_i, R* = r_i).
std::optional<Contact> sphereWallContact(const BodyState& i, double radiusI, const Vec3& wallPoint,
                                         const Vec3& wallNormal, const Vec3& wallVelocity);

}  // namespace idem::contact
