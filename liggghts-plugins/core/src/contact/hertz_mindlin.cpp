#include "idem/contact/hertz_mindlin.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include "idem/constants.h"

namespace idem::contact {

double tsujiDampingRatio(double restitution) {
  if (!(restitution > 0.0) || restitution > 1.0)
    throw std::invalid_argument("coefficientRestitution must lie in (0, 1], got " +
                                std::to_string(restitution));
  if (restitution == 1.0) return 0.0;
  const double lnE = std::log(restitution);
  return -lnE / std::sqrt(kPi * kPi + lnE * lnE);  // eq. 13
}

double hertzRestitution(double dampingRatio, bool clampTension) {
  // Dimensionless impact: x = X x0, t = T t0 with t0^2 = m/(K x0^{1/2}) and x0 = v0 t0 give
  //   X'' = -X^{3/2} - sqrt(5) eta X^{1/4} X',  X(0) = 0, X'(0) = 1,
  // so the rebound speed -X'(T_end) is the restitution, for any v0, m, K.
  const double c = std::sqrt(5.0) * dampingRatio;
  auto accel = [c, clampTension](double x, double v) {
    if (x <= 0.0) return 0.0;
    double f = -std::pow(x, 1.5) - c * std::pow(x, 0.25) * v;
    if (clampTension) f = std::min(f, 0.0);
    return f;
  };
  const double h = 2e-5;
  double x = 0.0, v = 1.0;
  for (int step = 0; step < 5000000; ++step) {  // T < 100 (a contact lasts ~3.2)
    // classical RK4 on (x, v)
    const double k1x = v, k1v = accel(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = accel(x + h * k3x, v + h * k3v);
    const double xNew = x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double vNew = v + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (step > 0 && xNew <= 0.0) {
      // linear interpolation of the velocity at the crossing X = 0
      const double w = x / (x - xNew);
      return -(v + w * (vNew - v));
    }
    if (clampTension && vNew < 0.0 && accel(xNew, vNew) == 0.0) return -vNew;  // force-free exit
    x = xNew;
    v = vNew;
  }
  // Over-damped: the body creeps out (X ~ T^-4) and leaves with a vanishing speed.
  return std::max(0.0, -v);
}

double exactDampingRatio(double restitution, bool clampTension) {
  if (!(restitution > 0.0) || restitution > 1.0)
    throw std::invalid_argument("coefficientRestitution must lie in (0, 1], got " +
                                std::to_string(restitution));
  if (restitution == 1.0) return 0.0;
  // hertzRestitution decreases monotonically with eta: bisect.
  double lo = 0.0, hi = 1.0;
  while (hertzRestitution(hi, clampTension) > restitution) {
    hi *= 2.0;
    if (hi > 1e3)
      throw std::invalid_argument("coefficientRestitution " + std::to_string(restitution) +
                                  " is not reachable with a Hertz dashpot");
  }
  for (int it = 0; it < 60 && hi - lo > 1e-12; ++it) {
    const double mid = 0.5 * (lo + hi);
    (hertzRestitution(mid, clampTension) > restitution ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

PairParameters makePairParameters(const Material& i, const Material& j, double restitution,
                                  double staticFriction, double dynamicFriction,
                                  RestitutionMapping mapping, bool limitForce) {
  auto check = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument(what);
  };
  check(i.youngsModulus > 0.0 && j.youngsModulus > 0.0, "youngsModulus must be > 0");
  check(i.poissonsRatio > -1.0 && i.poissonsRatio < 0.5 && j.poissonsRatio > -1.0 &&
            j.poissonsRatio < 0.5,
        "poissonsRatio must lie in (-1, 0.5)");
  check(staticFriction >= 0.0, "coefficientFriction must be >= 0, got " +
                                   std::to_string(staticFriction));
  check(dynamicFriction >= 0.0 && dynamicFriction <= staticFriction,
        "coefficientFrictionDynamic must lie in [0, coefficientFriction], got " +
            std::to_string(dynamicFriction));
  PairParameters p;
  p.reducedModulus = reducedModulus(i, j);
  p.poissonFactor = (1.0 - i.poissonsRatio) / (2.0 - i.poissonsRatio) +
                    (1.0 - j.poissonsRatio) / (2.0 - j.poissonsRatio);
  p.staticFriction = staticFriction;
  p.dynamicFriction = dynamicFriction;
  p.dampingRatio = mapping == RestitutionMapping::Tsuji ? tsujiDampingRatio(restitution)
                                                        : exactDampingRatio(restitution, limitForce);
  p.tangentialDampingRatio = tsujiDampingRatio(restitution);  // eq. 13
  p.shearModulus = 1.0 / (2.0 * (2.0 - i.poissonsRatio) * (1.0 + i.poissonsRatio) / i.youngsModulus +
                          2.0 * (2.0 - j.poissonsRatio) * (1.0 + j.poissonsRatio) / j.youngsModulus);
  p.limitForce = limitForce;
  return p;
}

void TangentialHistory::toArray(double* out) const {
  for (int d = 0; d < 3; ++d) out[d] = springForce[d];
  for (int d = 0; d < 3; ++d) out[3 + d] = turningAxis[d];
  out[6] = turningForce;
  out[7] = reversalForce;
  out[8] = static_cast<double>(state);
}

TangentialHistory TangentialHistory::fromArray(const double* in) {
  TangentialHistory h;
  h.springForce = Vec3(in[0], in[1], in[2]);
  h.turningAxis = Vec3(in[3], in[4], in[5]);
  h.turningForce = in[6];
  h.reversalForce = in[7];
  h.state = static_cast<State>(static_cast<int>(in[8]));
  return h;
}

namespace {

constexpr double kSqrt5 = 2.23606797749978969641;

/// Hertz force of eqs. 5-7 with two square roots: the normal stiffness
/// k_n = K_H s^{1/2} = 4/3 E* sqrt(R* s), the elastic load P = k_n s = K_H s^{3/2}, and the
/// dashpot C_H s^{1/4} = sqrt(5) eta sqrt(m* K_H) s^{1/4} = sqrt(5) eta sqrt(m* k_n).
struct NormalForce {
  double stiffness;  ///< k_n
  double elastic;    ///< P
  double total;      ///< F_n
};
inline NormalForce normalForce(double overlap, double overlapRate, double equivalentRadius,
                               double effectiveMass, const PairParameters& p,
                               double dashpotStiffnessRatio = 1.0) {
  const double kn = 4.0 / 3.0 * p.reducedModulus * std::sqrt(equivalentRadius * overlap);
  const double elastic = kn * overlap;
  double total = elastic + kSqrt5 * p.dampingRatio *
                               std::sqrt(effectiveMass * kn * dashpotStiffnessRatio) * overlapRate;
  if (p.limitForce && total < 0.0) total = 0.0;
  return {kn, elastic, total};
}

/// 1/sqrt(1 - c2) for the rescaling of a unit-length direction whose component c along the
/// new normal was removed (c2 = c^2). The normal turns by a tiny angle per step, so the
/// series (error 5/16 c2^3 < 4e-17 for c2 < 1e-5) almost always replaces sqrt and division.
inline double inverseCosine(double c2) {
  if (c2 < 1e-5) return 1.0 + c2 * (0.5 + 0.375 * c2);
  return 1.0 / std::sqrt(1.0 - c2);
}

}  // namespace

double hertzNormalForce(double overlap, double overlapRate, double equivalentRadius,
                        double effectiveMass, const PairParameters& p) {
  return normalForce(overlap, overlapRate, equivalentRadius, effectiveMass, p).total;
}

namespace {

/// Masing branch of Mindlin–Deresiewicz in closed form (displacement form of eq. 11-12):
/// starting at normalised force `f` (= q / mu P) on a branch of size `scale` (1 for the virgin
/// curve, 2 for unloading/reloading, Masing's rule) from its origin `f0`, advance the branch by
/// a displacement `advance` >= 0 (normalised by s_tau,max). Returns the new normalised force;
/// sets `theta`, the tangent-stiffness factor (1 - used)^{1/3} at the start of the step
/// (Thornton 1991), and `slipped` when the branch is exhausted (gross sliding).
inline double advanceBranch(double f, double f0, double scale, double advance, double& theta,
                            bool& slipped) {
  // virgin: f - f0 = scale (1 - zeta^{3/2}) with zeta = 1 - s/(scale s_max)   (eq. 11-12)
  const double used = std::clamp((f - f0) / scale, 0.0, 1.0);
  theta = cubeRootOfUnitInterval(1.0 - used);            // one cube root serves both
  const double zeta = theta * theta - advance / scale;  // (1 - used)^{2/3} - advance
  slipped = zeta <= 0.0;
  const double z = std::max(zeta, 0.0);
  return f0 + scale * (1.0 - z * std::sqrt(z));
}

}  // namespace

namespace {
/// The normal part that both tangential laws share (eqs. 5-8): F_n along the normal, written
/// into `out`; the normal relative speed and the Hertz force for the tangential part.
struct NormalPart {
  double vn;
  NormalForce hertz;
};
inline NormalPart normalPart(const ContactKinematics& k, const PairParameters& p, ContactForce& out) {
  const double vn = k.relativeVelocity.dot(k.normal);
  const NormalForce hertz =
      normalForce(k.overlap, -vn, k.equivalentRadius, k.effectiveMass, p, k.dashpotStiffnessRatio);
  out.normalForceMagnitude = hertz.total;
  out.normalForce = hertz.total * k.normal;
  return {vn, hertz};
}
}  // namespace

ContactForce hertzMindlin(const ContactKinematics& k, const PairParameters& p,
                          const TangentialHistory& history, double dt) {
  ContactForce out;
  const Vec3& n = k.normal;
  const auto [vn, hertz] = normalPart(k, p, out);
  const double fn = hertz.total;

  // Mindlin–Deresiewicz spring: curves scaled by mu P with P the elastic (Hertz) load, so that
  // k_t0 = 8 G* a exactly; Coulomb limit mu F_n with the total, non-negative normal force.
  const double muP = p.staticFriction * hertz.elastic;
  const double coulomb = std::max(fn, 0.0);
  if (muP <= 0.0 || coulomb <= 0.0) {
    out.history = TangentialHistory();  // no friction, or no load: nothing to remember
    return out;
  }
  // s_tau,max = mu s_n / poissonFactor (eq. 14), so 1/s_tau,max = poissonFactor k_n / (mu P)
  // and k_t0 = 3/2 mu P / s_tau,max = 3/2 poissonFactor k_n: one division for all three.
  const double inverseMuP = 1.0 / muP;
  const double inverseSMax = p.poissonFactor * hertz.stiffness * inverseMuP;
  const double kt0 = 1.5 * p.poissonFactor * hertz.stiffness;

  TangentialHistory h = history;
  // Keep the spring in the current tangent plane with its magnitude (the frame turns).
  Vec3 q = h.springForce;
  const double qSquared = q.squaredNorm();
  double qMag = 0.0;
  Vec3 qDirection = Vec3::Zero();
  if (qSquared > 0.0) {
    qMag = std::sqrt(qSquared);
    const double inverseQ = 1.0 / qMag;
    const double c = q.dot(n) * inverseQ;
    if (c * c < 1.0) {
      qDirection = (q * inverseQ - c * n) * inverseCosine(c * c);
      q = qMag * qDirection;
    } else {  // the spring lies along the normal: nothing of it is left in the plane
      q = Vec3::Zero();
      qMag = 0.0;
    }
  }

  const Vec3 vt = k.relativeVelocity - vn * n;
  const Vec3 ds = vt * dt;  // increment of s_tau

  // Direction along which the 1-D Masing rules act: the turning axis once unloading has begun,
  // the spring's own direction (or the motion's, from rest) on the virgin curve.
  Vec3 axis;
  double f;                    // normalised spring force along the axis
  Vec3 qPerp = Vec3::Zero();   // spring force across the axis
  const double axisNormal = h.turningAxis.dot(n);
  const bool onVirginCurve =
      h.state == TangentialHistory::VirginLoading || h.state == TangentialHistory::Sliding;
  if (!onVirginCurve && !(axisNormal * axisNormal < 1.0))
    h.state = TangentialHistory::VirginLoading;  // the turning axis left the plane: start afresh
  if (h.state == TangentialHistory::VirginLoading || h.state == TangentialHistory::Sliding) {
    if (qMag > 0.0) {
      axis = qDirection;
      f = qMag * inverseMuP;
    } else {
      const double dsSquared = ds.squaredNorm();
      if (dsSquared == 0.0) {  // at rest with no spring: nothing happens this step
        h.springForce = q;
        out.history = h;
        return out;
      }
      axis = ds / std::sqrt(dsSquared);
      f = 0.0;
    }
  } else {
    // the stored axis is unit: remove its normal component and restore the length
    axis = (h.turningAxis - axisNormal * n) * inverseCosine(axisNormal * axisNormal);
    const double qAlong = q.dot(axis);
    f = qAlong * inverseMuP;
    qPerp = q - qAlong * axis;
  }
  const double dsAlong = ds.dot(axis);
  const double along = dsAlong * inverseSMax;  // normalised displacement along the axis
  const Vec3 dsPerp = ds - dsAlong * axis;

  bool slipped = false;
  double theta = 1.0;
  switch (h.state) {
    case TangentialHistory::VirginLoading:
    case TangentialHistory::Sliding:
      if (along >= 0.0) {
        f = advanceBranch(f, 0.0, 1.0, along, theta, slipped);
        h.state = TangentialHistory::VirginLoading;
        break;
      }
      h.state = TangentialHistory::Unloading;  // reversal on the virgin curve: q* = f
      h.turningForce = std::min(f, 1.0);
      [[fallthrough]];
    case TangentialHistory::Unloading:
      if (along <= 0.0) {
        // unloading branch from +tau1 downwards: mirror it so that it advances upwards
        f = -advanceBranch(-f, -h.turningForce, 2.0, -along, theta, slipped);
        if (f <= -h.turningForce) {  // past the mirror point: virgin curve in the -axis direction
          h.state = TangentialHistory::VirginLoading;
          axis = -axis;
          f = -f;
        }
        break;
      }
      h.state = TangentialHistory::Reloading;  // reversal on the unloading branch: q** = f
      h.reversalForce = f;
      [[fallthrough]];
    case TangentialHistory::Reloading:
      if (along >= 0.0) {
        f = advanceBranch(f, h.reversalForce, 2.0, along, theta, slipped);
        if (f >= h.turningForce) h.state = TangentialHistory::VirginLoading;  // rejoined
      } else {
        // reversal on the reloading branch: a new unloading branch from here (Masing's
        // extended rules would return to the older branch; this memory is not kept).
        h.state = TangentialHistory::Unloading;
        h.turningForce = f;
        f = -advanceBranch(-f, -h.turningForce, 2.0, -along, theta, slipped);
      }
      break;
  }
  const double kt = kt0 * theta;
  q = f * muP * axis + qPerp + kt * dsPerp;

  // Tangential dashpot of eq. 11: eta_tau zeta^{1/4} sqrt(6 mu F_n m*/s_max) = 2 eta_tau sqrt(m* k_t).
  Vec3 ft = -q - (2.0 * p.tangentialDampingRatio * std::sqrt(k.effectiveMass * kt)) * vt;

  // Coulomb limit: static while sticking, dynamic once sliding.
  const double stick = p.staticFriction * coulomb;
  const double slide = p.dynamicFriction * coulomb;
  const double limit = history.state == TangentialHistory::Sliding ? slide : stick;
  const double ftSquared = ft.squaredNorm();
  if (slipped || ftSquared > limit * limit) {
    // gross sliding: Coulomb's mu_d F_n along the trial force (the exhausted spring included)
    if (ftSquared > 0.0) ft *= slide / std::sqrt(ftSquared);
    q = -ft;  // the spring carries the sliding force; the dashpot is dropped while sliding
    h.state = TangentialHistory::Sliding;
    out.sliding = true;
  }
  out.tangentialForce = ft;
  h.springForce = q;
  h.turningAxis = axis;
  out.history = h;
  return out;
}

ContactForce hertzHistory(const ContactKinematics& k, const PairParameters& p, const Vec3& shear,
                          double dt, bool updateHistory) {
  ContactForce out;
  const Vec3& n = k.normal;
  const auto [vn, hertz] = normalPart(k, p, out);
  const double fn = hertz.total;

  const Vec3 vt = k.relativeVelocity - vn * n;
  Vec3 s = shear;
  if (updateHistory) {
    s += vt * dt;
    s -= s.dot(n) * n;  // into the tangent plane; the length is not restored (as LIGGGHTS)
  }
  const double sMag = s.norm();
  const double kt = 8.0 * p.shearModulus * std::sqrt(k.equivalentRadius * k.overlap);
  Vec3 ft = -kt * s;
  const double elastic = kt * sMag;
  const double friction = p.staticFriction * std::abs(fn);
  if (elastic > friction) {  // Coulomb: the spring force capped, no dashpot
    if (sMag != 0.0) {
      ft *= friction / elastic;
      if (updateHistory) s = -ft / kt;
    } else {
      ft = Vec3::Zero();
    }
    out.sliding = true;
  } else {
    constexpr double kSqrtFiveSixths = 0.91287092917527685576;  // sqrt(5/6)
    ft -= (2.0 * kSqrtFiveSixths * p.tangentialDampingRatio * std::sqrt(kt * k.effectiveMass)) * vt;
  }
  out.tangentialForce = ft;
  out.history.springForce = s;
  return out;
}

}  // namespace idem::contact
