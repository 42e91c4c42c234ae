#include "idem/contact/sphere_contact.h"

#include <cmath>
#include <limits>

namespace idem::contact {

std::optional<Contact> sphereWallContact(const BodyState& i, double radiusI, const Vec3& wallPoint,
                                         const Vec3& wallNormal, const Vec3& wallVelocity) {
  const double gap = (i.position - wallPoint).dot(wallNormal);
  const double overlap = radiusI - gap;
  if (overlap <= 0.0) return std::nullopt;
  Contact c;
  ContactKinematics& k = c.kinematics;
  k.normal = wallNormal;
  k.overlap = overlap;
  c.leverI = -(radiusI - 0.5 * overlap) * wallNormal;
  c.leverJ = Vec3::Zero();
  k.relativeVelocity = i.velocity + i.angularVelocity.cross(c.leverI) - wallVelocity;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  k.equivalentRadius = equivalentRadius(2.0 * radiusI, kInf);
  k.effectiveMass = effectiveMass(i.mass, kInf);
  return c;
}

}  // namespace idem::contact
