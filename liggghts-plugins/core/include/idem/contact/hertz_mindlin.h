// Hertz normal contact and Mindlin–Deresiewicz tangential contact, as plain functions.
//
// Specification: Xiong et al., "Microscopic origins of shape effects on migration and
// clogging of fines in porous media using coupled CFD-iDEM" (the seed paper), eqs. 5-14.
//
// Sign convention (stated once, used everywhere):
//   * `normal` is the unit vector pointing from body j to body i;
//   * `relativeVelocity` is v_i - v_j at the contact point;
//   * every force returned is the force ON BODY i (body j receives its negative);
//   * overlap s_n > 0 means the bodies interpenetrate.
//
// Deviations from the paper, each deliberate and documented in docs/pair_hertz_mindlin.md:
//   * eq. 5 prints the dashpot as C_H s_n^{1/2} ds_n/dt; that is dimensionally inconsistent
//     with eq. 7. The consistent form (Tsuji et al. 1992, and LIGGGHTS's `hertz`) is
//     C_H s_n^{1/4} ds_n/dt, which is what is implemented; with it C_H of eq. 7 is exactly
//     LIGGGHTS's 2 sqrt(5/6) beta sqrt(S_n m*) and the restitution does not depend on speed.
//   * eq. 11 is the virgin-loading branch of Mindlin–Deresiewicz. It is integrated
//     incrementally (k_t = k_t0 theta, Thornton 1991) so that unloading and reloading
//     follow Masing's rule, which eq. 11 alone cannot express. On monotonic loading at
//     constant normal load the two are identical (unit-tested).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <cstring>

namespace idem::contact {

using Vec3 = Eigen::Vector3d;

/// Elastic constants of one material (one LIGGGHTS atom type, or a wall).
struct Material {
  double youngsModulus = 0.0;  ///< E [Pa]
  double poissonsRatio = 0.0;  ///< nu [-]
};

/// How the damping ratio eta is obtained from the coefficient of restitution.
enum class RestitutionMapping {
  Tsuji,  ///< eta = -ln e / sqrt(pi^2 + ln^2 e): the paper's eq. 13 (and LIGGGHTS's `hertz`)
  Exact,  ///< eta chosen so that a Hertz impact really rebounds with e (solved numerically)
};

/// Constants of one pair of materials, computed once per type pair (never per step).
struct PairParameters {
  double reducedModulus = 0.0;   ///< E*, eq. 8
  double poissonFactor = 0.0;    ///< (1-nu_i)/(2-nu_i) + (1-nu_j)/(2-nu_j), eq. 14
  double staticFriction = 0.0;   ///< mu (static), Coulomb limit of the sticking spring
  double dynamicFriction = 0.0;  ///< mu (dynamic), Coulomb limit while sliding
  double dampingRatio = 0.0;     ///< eta of eq. 7 (normal)
  double tangentialDampingRatio = 0.0;  ///< eta_tau of eq. 13
  double shearModulus = 0.0;     ///< G* = 1/((2-nu_i)/G_i + (2-nu_j)/G_j) (LIGGGHTS's Geff; `history` law)
  bool limitForce = false;       ///< clamp the normal force at zero (no attraction at separation)
};

/// Reduced Young's modulus, eq. 8.
inline double reducedModulus(const Material& i, const Material& j) {
  return 1.0 / ((1.0 - i.poissonsRatio * i.poissonsRatio) / i.youngsModulus +
                (1.0 - j.poissonsRatio * j.poissonsRatio) / j.youngsModulus);
}

/// Equivalent radius from the equivalent-sphere diameters L_i, L_j, eq. 10.
/// An infinite diameter (a wall) gives L_i / 2.
inline double equivalentRadius(double diameterI, double diameterJ) {
  if (std::isinf(diameterJ)) return 0.5 * diameterI;
  if (std::isinf(diameterI)) return 0.5 * diameterJ;
  return diameterI * diameterJ / (2.0 * (diameterI + diameterJ));
}

/// Effective mass, eq. 9. An infinite mass (a wall) gives the other mass.
inline double effectiveMass(double massI, double massJ) {
  if (std::isinf(massJ)) return massI;
  if (std::isinf(massI)) return massJ;
  return massI * massJ / (massI + massJ);
}

/// x^{1/3} for x in [0, 1] (the Mindlin–Deresiewicz stiffness factor), to a few ulp of
/// std::cbrt and several times cheaper; 0 for x <= 0. Inline: it is on every contact's path.
inline double cubeRootOfUnitInterval(double x) {
  // Not std::cbrt: its general path (frexp/ldexp/scalbn) costs about a sixth of a sphere
  // contact. On [0, 1]: a bit-level first guess (the exponent divided by 3, Kahan's constant), two
  // Halley steps (cubic convergence: ~5 % -> 1e-4 -> 1e-13) and one Newton step (-> rounding).
  if (!(x > 2.2250738585072014e-308)) return 0.0;  // 0, subnormals (theta = 0: the spring is exhausted)
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  bits = bits / 3 + 0x2A9F7893782DA1CEULL;
  double y;
  std::memcpy(&y, &bits, sizeof y);
  for (int k = 0; k < 2; ++k) {
    const double y3 = y * y * y;
    y *= (y3 + 2.0 * x) / (2.0 * y3 + x);
  }
  return y - (y * y * y - x) / (3.0 * y * y);
}


/// Damping ratio of eq. 13, the mapping the paper uses for both eta and eta_tau.
double tsujiDampingRatio(double restitution);

/// Restitution that a Hertz spring with the s^{1/4} dashpot of damping ratio eta really
/// produces in a free head-on impact (independent of speed, radius and stiffness).
/// With clampTension the normal force is not allowed to pull.
double hertzRestitution(double dampingRatio, bool clampTension);

/// Inverse of hertzRestitution: the damping ratio that yields `restitution` exactly.
double exactDampingRatio(double restitution, bool clampTension);

/// Builds the per-pair constants from the two materials and the pair coefficients.
PairParameters makePairParameters(const Material& i, const Material& j, double restitution,
                                  double staticFriction, double dynamicFriction,
                                  RestitutionMapping mapping, bool limitForce);

/// Per-contact state of the Mindlin–Deresiewicz law (the "history" of a contact).
/// The spring force is stored dimensional; turning points are stored as fractions of
/// mu_s * F_n so that they follow a changing normal load.
struct TangentialHistory {
  enum State : int { VirginLoading = 0, Unloading = 1, Reloading = 2, Sliding = 3 };

  Vec3 springForce = Vec3::Zero();  ///< q = -F_tau(elastic): points along s_tau
  Vec3 turningAxis = Vec3::Zero();  ///< direction of q at the last reversal
  double turningForce = 0.0;        ///< q*/(mu F_n) at the last reversal from loading
  double reversalForce = 0.0;       ///< q**/(mu F_n) at the reversal from unloading (signed on turningAxis)
  State state = VirginLoading;

  /// Number of doubles this history occupies when flattened (for LIGGGHTS storage).
  static constexpr int kSize = 9;
  void toArray(double* out) const;
  static TangentialHistory fromArray(const double* in);
};

/// Kinematics of one contact, computed by the geometry layer (spheres, polyhedra, walls).
struct ContactKinematics {
  double overlap = 0.0;               ///< s_n > 0
  Vec3 normal = Vec3::UnitZ();        ///< unit, from j to i
  Vec3 relativeVelocity = Vec3::Zero();  ///< v_i - v_j at the contact point
  double equivalentRadius = 0.0;      ///< R*, eq. 10
  double effectiveMass = 0.0;         ///< m*, eq. 9
  double twistRate = 0.0;             ///< (omega_i - omega_j) . normal: set only for twisting (twisting.h)
  /// The normal dashpot's stiffness over the Hertz k_n of `overlap` (eq. 7 uses k_n: 1). A
  /// contact made of several Hertz springs in parallel (fix wall/polyhedron's corners,
  /// `dashpot corners`) passes the sum of their stiffnesses over k_n, so that each spring has
  /// its own dashpot of eq. 7.
  double dashpotStiffnessRatio = 1.0;
};

/// What the law returns: the force on body i and the history for the next step.
struct ContactForce {
  Vec3 normalForce = Vec3::Zero();
  Vec3 tangentialForce = Vec3::Zero();
  double normalForceMagnitude = 0.0;  ///< F_n (signed; negative only without limitForce)
  bool sliding = false;
  TangentialHistory history;
};

/// Hertz normal force magnitude, eqs. 5-7 (s^{1/4} dashpot, see the header comment).
/// overlapRate = ds_n/dt (positive while approaching).
double hertzNormalForce(double overlap, double overlapRate, double equivalentRadius,
                        double effectiveMass, const PairParameters& p);

/// Maximum relative tangential displacement before sliding, eq. 14.
inline double maxTangentialDisplacement(double overlap, double friction, const PairParameters& p) {
  return friction * overlap / p.poissonFactor;
}

/// Initial tangential stiffness k_t0 = d F_tau / d s_tau at s_tau = 0 of eq. 11:
/// 3/2 mu F_n / s_tau,max = 3/2 K_H s_n^{1/2} * poissonFactor (= 8 G* a, Mindlin 1949).
inline double initialTangentialStiffness(double overlap, double equivalentRadius,
                                         const PairParameters& p) {
  const double kH = 4.0 / 3.0 * p.reducedModulus * std::sqrt(equivalentRadius);
  return 1.5 * kH * std::sqrt(overlap) * p.poissonFactor;
}

/// The full law for one step of length dt: Hertz (eqs. 5-10) + Mindlin–Deresiewicz
/// (eqs. 11-14) with Coulomb limit. Pure: the caller stores `result.history`.
ContactForce hertzMindlin(const ContactKinematics& k, const PairParameters& p,
                          const TangentialHistory& history, double dt);

/// The tangential laws a hertz/mindlin style can use (keyword `tangential`).
enum class TangentialLaw {
  MindlinDeresiewicz,  ///< eqs. 11-14 with Masing's rules (hertzMindlin), the default
  History,             ///< LIGGGHTS's `tangential history` (hertzHistory)
};

/// Hertz (the same normal force as hertzMindlin) + the incremental linear spring of
/// LIGGGHTS's `gran model hertz tangential history`: the shear displacement s (stored in
/// history.springForce, the rest of the record stays zero) grows by v_t dt and is projected
/// onto the current tangent plane (its normal component removed, its length not restored);
/// F_t = -k_t s - gamma_t v_t with k_t = 8 G* sqrt(R* s_n) and
/// gamma_t = 2 sqrt(5/6) eta_tau sqrt(k_t m*); if k_t |s| > mu |F_n| (mu the static friction,
/// F_n the total normal force) F_t = -mu |F_n| s/|s| (no dashpot) and s = -F_t / k_t.
/// With updateHistory false (LIGGGHTS's setup force evaluation, `shearupdate` 0) s is neither
/// advanced nor projected nor capped: the force is that of the stored s.
ContactForce hertzHistory(const ContactKinematics& k, const PairParameters& p, const Vec3& shear,
                          double dt, bool updateHistory);

/// The leading doubles of a contact's flat record that the selected law reads and writes:
/// `history` keeps only its shear displacement (the rest of the record stays zero).
inline int lawFootprint(TangentialLaw law) {
  return law == TangentialLaw::History ? 3 : TangentialHistory::kSize;
}

/// Stores a law's history into the contact's flat record, writing only its footprint (the
/// rest of a `history` record is zero already; not touching it spares a cache line).
inline void storeHistory(TangentialLaw law, const TangentialHistory& history, double* record) {
  if (law == TangentialLaw::History) {
    for (int d = 0; d < 3; ++d) record[d] = history.springForce[d];
  } else {
    history.toArray(record);
  }
}

/// One step of the selected law from the contact's flat record (TangentialHistory::kSize
/// doubles): the single call of the force loops. With updateHistory false (a run's setup)
/// neither law advances its history.
inline ContactForce contactLaw(TangentialLaw law, const ContactKinematics& k,
                               const PairParameters& p, const double* record, double dt,
                               bool updateHistory) {
  if (law == TangentialLaw::History)
    return hertzHistory(k, p, Vec3(record[0], record[1], record[2]), dt, updateHistory);
  const TangentialHistory stored = TangentialHistory::fromArray(record);
  if (updateHistory) return hertzMindlin(k, p, stored, dt);
  // A run's setup (LIGGGHTS's `shearupdate` 0): the force of the stored spring, no increment,
  // and the record unchanged, so that a run continued by another `run` (or resumed from a
  // checkpoint) advances each contact once per step, as one run does.
  ContactForce setup = hertzMindlin(k, p, stored, 0.0);
  setup.history = stored;
  return setup;
}

}  // namespace idem::contact
