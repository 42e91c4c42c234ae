#include "idem/contact/twisting.h"

#include <algorithm>
#include <cmath>

#include "idem/constants.h"

namespace idem::contact {

TwistingPatch twistingPatch(double overlap, double equivalentRadius, double patchArea) {
  const double hertzSquared = equivalentRadius * overlap;  // a_H^2 = R* s_n
  const double hertzRadius = std::sqrt(hertzSquared);
  TwistingPatch patch{3.0 * kPi / 16.0 * hertzRadius, 0.5 * hertzSquared};  // Lubkin's slip
  const double discSquared = patchArea / kPi;
  const double discRadius = 2.0 / 3.0 * std::sqrt(discSquared);  // uniform pressure on a disc
  if (discRadius > patch.frictionRadius) patch = {discRadius, 0.5 * discSquared};
  return patch;
}

TwistingMoment twistingMoment(const ContactKinematics& k, const PairParameters& p,
                              double normalForce, double patchArea, double twist, double dt,
                              bool updateHistory) {
  TwistingMoment out;
  const TwistingPatch patch = twistingPatch(k.overlap, k.equivalentRadius, patchArea);
  const double limit = p.staticFriction * std::max(normalForce, 0.0) * patch.frictionRadius;  // T1
  const double kt = initialTangentialStiffness(k.overlap, k.equivalentRadius, p);
  const double stiffness = kt * patch.gyrationSquared;  // T2
  if (!(limit > 0.0) || !(stiffness > 0.0)) return out;  // no friction or no load: no memory
  const double theta = updateHistory ? twist + k.twistRate * dt : twist;  // T3
  if (stiffness * std::abs(theta) > limit) {
    out.moment = theta > 0.0 ? -limit : limit;
    out.twist = updateHistory ? -out.moment / stiffness : theta;
    out.sliding = true;
    return out;
  }
  const double damping =
      2.0 * p.tangentialDampingRatio * std::sqrt(k.effectiveMass * kt) * patch.gyrationSquared;
  out.moment = -stiffness * theta - damping * k.twistRate;
  out.twist = theta;
  return out;
}

}  // namespace idem::contact
