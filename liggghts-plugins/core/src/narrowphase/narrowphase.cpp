// Method dispatch and the bridge to the contact law; see idem/narrowphase/narrowphase.h.
#include "idem/narrowphase/narrowphase.h"

#include <limits>

namespace idem::narrowphase {

ContactResult collide(const Body& i, const Body& j, const NarrowPhaseOptions& options,
                      SeparationCache& cache) {
  switch (options.method) {
    case Method::Exact:
      return exactContact(i, j, options.exact);
    case Method::Fast:
      break;
  }
  return fastContact(i, j, cache, options.fast);
}

std::optional<contact::Contact> makeContact(const ContactResult& result,
                                            const contact::BodyState& i, double diameterI,
                                            const contact::BodyState& j, double diameterJ) {
  if (result.status != ContactStatus::Colliding || !(result.overlap > 0.0)) return std::nullopt;
  contact::Contact c;
  contact::ContactKinematics& k = c.kinematics;
  k.overlap = result.overlap;
  k.normal = result.normal;
  c.leverI = result.contactPoint - i.position;
  c.leverJ = result.contactPoint - j.position;
  k.relativeVelocity = (i.velocity + i.angularVelocity.cross(c.leverI)) -
                       (j.velocity + j.angularVelocity.cross(c.leverJ));
  k.equivalentRadius = contact::equivalentRadius(diameterI, diameterJ);  // eq. 10
  k.effectiveMass = contact::effectiveMass(i.mass, j.mass);              // eq. 9
  return c;
}

std::optional<contact::Contact> makeWallContact(const ContactResult& result,
                                                const contact::BodyState& i, double diameterI,
                                                const Vec3& wallVelocity) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  contact::BodyState wall;
  wall.position = result.contactPoint;  // lever arm zero: no wall spin
  wall.velocity = wallVelocity;
  wall.mass = kInf;
  std::optional<contact::Contact> c = makeContact(result, i, diameterI, wall, kInf);
  if (c) c->leverJ = Vec3::Zero();
  return c;
}

}  // namespace idem::narrowphase
