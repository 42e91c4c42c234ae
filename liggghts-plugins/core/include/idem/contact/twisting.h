// Twisting friction of a contact patch: the moment about the contact normal with which a
// contact of finite size resists the relative spin (omega_i - omega_j) . n of its bodies.
//
// The seed paper is silent: its Hertz–Mindlin force acts at one point, which resists no spin
// about the normal, so a polyhedron settled on a face keeps turning about it for ever. The
// term below is the standard elastic–Coulomb twisting spring (Marshall, J. Comput. Phys. 228,
// 2009; LAMMPS's `twisting marshall`) with the patch of the polyhedral contact:
//
//   (T1)  M_max = mu F_n a_mu                      Coulomb friction over the patch
//   (T2)  k_tw  = k_t a_J^2,  c_tw = c_t a_J^2     elastic twist stiffness and its dashpot
//   (T3)  theta <- theta + w_n dt;  M = -k_tw theta - c_tw w_n;
//         if k_tw |theta| > M_max:  M = -M_max sign(theta), theta = -M / k_tw  (no dashpot)
//
// with w_n = (omega_i - omega_j) . n, k_t = 8 G* a_H the law's Mindlin stiffness at its depth
// (initialTangentialStiffness), c_t = 2 eta_tau sqrt(m* k_t), mu the static friction, F_n the
// total normal force (not negative). a_J^2 = a^2 / 2 spreads the law's tangential spring (and
// dashpot) uniformly over a disc of radius a (Marshall's choice), so that the twist is as stiff
// as the contact is in shear: its frequency is that of the tangential spring times
// sqrt(m a^2 / 2 I), and it needs no shorter time step. The patch radius a and a_mu are the
// larger (by a_mu) of
//   * the Hertz circle a_H = sqrt(R* s_n) with Hertz's pressure: a_mu = 3 pi/16 a_H (Lubkin
//     1951, the slip moment of a twisted Hertz contact);
//   * a uniformly loaded disc of the overlap polygon's area A, a = sqrt(A / pi): a_mu = 2/3 a
//     (for a square face 1.7 % below the square's own 0.3826 side).
// Lubkin's elastic twist stiffness of a Hertz contact is 2 (2 - nu)/3 k_t a_H^2 (identical
// materials), 2.3 times a_J^2 k_t at nu = 0.3: the elastic twist before slip is softer than a
// Hertz contact's; the Coulomb limit (T1), which decides spin-down and creep, is not affected.
// Sign convention as hertz_mindlin.h: the moment returned acts on body i about +n; body j
// receives its negative. A pure couple: no force, linear and angular momentum are kept.
// The twist and the tangential force have independent Coulomb limits (as Marshall's): a
// sliding and spinning contact is not held to a combined limit surface.
#pragma once

#include "idem/contact/hertz_mindlin.h"

namespace idem::contact {

/// The patch as the twisting law sees it: M_max = mu F_n frictionRadius (T1) and
/// k_tw = k_t gyrationSquared (T2).
struct TwistingPatch {
  double frictionRadius = 0.0;   ///< a_mu = (integral of p rho dA) / F_n
  double gyrationSquared = 0.0;  ///< a_J^2 = a^2 / 2
};

/// The patch of a contact of depth `overlap` and equivalent radius R* whose overlap polygon has
/// area `patchArea` (0 for a point-like contact): the larger of the Hertz circle and the disc.
TwistingPatch twistingPatch(double overlap, double equivalentRadius, double patchArea);

/// What the twisting law returns: the moment on body i about +n and the new twist angle.
struct TwistingMoment {
  double moment = 0.0;  ///< M (T3)
  double twist = 0.0;   ///< theta, the contact's history (1 number)
  bool sliding = false;
};

/// One step of (T1)-(T3). `normalForce` is the law's F_n (ContactForce::normalForceMagnitude),
/// `twist` the stored theta. With updateHistory false (a run's setup) theta is not advanced,
/// as the tangential `history` law does.
TwistingMoment twistingMoment(const ContactKinematics& k, const PairParameters& p,
                              double normalForce, double patchArea, double twist, double dt,
                              bool updateHistory);

/// w_n of (T3), the relative spin about the normal. The geometry layer leaves
/// ContactKinematics::twistRate at 0; a style with twisting on sets it from this (a scene
/// without twisting pays nothing for it).
inline double twistRate(const Vec3& angularVelocityI, const Vec3& angularVelocityJ, const Vec3& normal) {
  return (angularVelocityI - angularVelocityJ).dot(normal);
}

/// Twisting models a hertz/mindlin style can use (keyword `twisting_friction`).
enum class TwistingModel {
  Off,    ///< the paper's single-point law: no moment about the normal (the default)
  Patch,  ///< (T1)-(T3)
};

/// Doubles of a contact's law record: the tangential history, then theta with `Patch`.
inline int lawRecordSize(TwistingModel twisting) {
  return TangentialHistory::kSize + (twisting == TwistingModel::Patch ? 1 : 0);
}

/// One step of a contact from its law record (lawRecordSize doubles): the tangential law
/// (contactLaw) and, with `Patch`, (T1)-(T3) on record[TangentialHistory::kSize]; the record is
/// updated in place. `moment` receives the twisting moment on body i about +n (0 with `Off`).
/// Inline: it is on every contact's path, and the law's dispatch folds into the force loop.
inline ContactForce contactStep(TangentialLaw law, TwistingModel twisting, const ContactKinematics& k,
                                double patchArea, const PairParameters& p, double* record, double dt,
                                bool updateHistory, double& moment) {
  ContactForce result = contactLaw(law, k, p, record, dt, updateHistory);
  storeHistory(law, result.history, record);
  moment = 0.0;
  if (twisting == TwistingModel::Patch) {
    double& theta = record[TangentialHistory::kSize];
    const TwistingMoment t = twistingMoment(k, p, result.normalForceMagnitude, patchArea, theta, dt,
                                            updateHistory);
    theta = t.twist;
    moment = t.moment;
  }
  return result;
}

}  // namespace idem::contact
