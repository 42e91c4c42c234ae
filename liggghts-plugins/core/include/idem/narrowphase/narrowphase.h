// Narrow phase of two convex polyhedra, method chosen at run time, and the thin bridge to the
// contact law: ContactResult (+ body states) -> idem::contact::Contact, so that the same
// Hertz–Mindlin law (hertz_mindlin.h) applies to spheres and polyhedra.
//
//   idem::narrowphase::NarrowPhaseOptions opt;      // opt.method = Method::Exact, ...
//   SeparationCache& cache = history_of(pair);     // FAST warm start, kept per pair
//   ContactResult c = collide(bodyI, bodyJ, opt, cache);
//   if (auto k = makeContact(c, stateI, L_i, stateJ, L_j)) force = hertzMindlin(k->kinematics,
//   ...);
//
// Two-phase detection (seed paper, Fig. 5a-b): the caller (the neighbour list with skin, the
// paper's 0.001 m "predetermined distance") supplies the candidate pairs; collide() is the
// second phase, on the true shapes.
#pragma once

#include <optional>

#include "idem/contact/sphere_contact.h"
#include "idem/narrowphase/exact_overlap.h"
#include "idem/narrowphase/gjk_epa.h"
#include "idem/narrowphase/walls.h"

namespace idem::narrowphase {

struct NarrowPhaseOptions {
  Method method = Method::Fast;
  FastOptions fast;
  ExactOptions exact;
};

/// Dispatch to fastContact or exactContact. The cache is used (and updated) by Fast only.
ContactResult collide(const Body& i, const Body& j, const NarrowPhaseOptions& options,
                      SeparationCache& cache);

/// Kinematics + lever arms of a colliding pair for the contact law, nothing otherwise.
///   overlap, normal            <- the narrow phase (normal from j to i);
///   lever arms                 <- contactPoint - position of each body;
///   relativeVelocity           <- (v_i + w_i x leverI) - (v_j + w_j x leverJ);
///   equivalentRadius           <- eq. 10 from the equivalent-sphere diameters L_i, L_j;
///   effectiveMass              <- eq. 9.
/// An infinite diameter and mass on j is a wall (see makeWallContact).
std::optional<contact::Contact> makeContact(const ContactResult& result,
                                            const contact::BodyState& i, double diameterI,
                                            const contact::BodyState& j, double diameterJ);

/// The same for a wall moving with `wallVelocity` (rigid, infinite mass and diameter, no spin).
std::optional<contact::Contact> makeWallContact(const ContactResult& result,
                                                const contact::BodyState& i, double diameterI,
                                                const Vec3& wallVelocity);

}  // namespace idem::narrowphase
