#include "idem/contact/hertz_mindlin.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

namespace idem::contact {

namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

double cubeRootOfUnitInterval(double x) {
  // libm's cbrt (frexp/ldexp/scalbn) was a sixth of the contact cost in the sphere benchmark.
  // On [0, 1]: a bit-level first guess (the exponent divided by 3, Kahan's constant), two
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

/// Elastic part K_H s^{3/2} and total Hertz force of eqs. 5-7, sharing the square roots.
struct NormalForce {
  double elastic;
  double total;
};
NormalForce normalForce(double overlap, double overlapRate, double equivalentRadius,
                        double effectiveMass, const PairParameters& p) {
  const double kH = 4.0 / 3.0 * p.reducedModulus * std::sqrt(equivalentRadius);  // eq. 6
  const double cH = std::sqrt(5.0) * p.dampingRatio * std::sqrt(effectiveMass * kH);  // eq. 7
  const double root4 = std::sqrt(std::sqrt(overlap));
  const double elastic = kH * overlap * root4 * root4;
  double total = elastic + cH * root4 * overlapRate;  // eq. 5 (s^{3/2}, s^{1/4})
  if (p.limitForce && total < 0.0) total = 0.0;
  return {elastic, total};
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
double advanceBranch(double f, double f0, double scale, double advance, double& theta,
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

ContactForce hertzMindlin(const ContactKinematics& k, const PairParameters& p,
                          const TangentialHistory& history, double dt) {
  ContactForce out;
  const Vec3& n = k.normal;
  const double vn = k.relativeVelocity.dot(n);
  const NormalForce hertz = normalForce(k.overlap, -vn, k.equivalentRadius, k.effectiveMass, p);
  const double fn = hertz.total;
  out.normalForceMagnitude = fn;
  out.normalForce = fn * n;

  // Mindlin–Deresiewicz spring: curves scaled by mu P with P the elastic (Hertz) load, so that
  // k_t0 = 8 G* a exactly; Coulomb limit mu F_n with the total, non-negative normal force.
  const double muP = p.staticFriction * hertz.elastic;
  const double coulomb = std::max(fn, 0.0);
  if (muP <= 0.0 || coulomb <= 0.0) {
    out.history = TangentialHistory();  // no friction, or no load: nothing to remember
    return out;
  }
  const double sMax = maxTangentialDisplacement(k.overlap, p.staticFriction, p);  // eq. 14
  const double kt0 = 1.5 * muP / sMax;  // = initialTangentialStiffness()

  TangentialHistory h = history;
  // Keep the spring and the turning axis in the current tangent plane (the frame turns).
  Vec3 q = h.springForce;
  const double qMag = q.norm();
  q -= q.dot(n) * n;
  if (const double m = q.norm(); m > 0.0) q *= qMag / m;
  Vec3 axis = h.turningAxis - h.turningAxis.dot(n) * n;
  if (const double m = axis.norm(); m > 0.0) axis /= m;

  const Vec3 vt = k.relativeVelocity - vn * n;
  const Vec3 ds = vt * dt;  // increment of s_tau

  // Direction along which the 1-D Masing rules act: the turning axis once unloading has begun,
  // the spring's own direction (or the motion's, from rest) on the virgin curve.
  if (h.state == TangentialHistory::VirginLoading || h.state == TangentialHistory::Sliding) {
    if (q.squaredNorm() > 0.0)
      axis = q.normalized();
    else if (ds.squaredNorm() > 0.0)
      axis = ds.normalized();
  }
  if (axis.squaredNorm() == 0.0) {  // at rest with no spring: nothing happens this step
    out.history = h;
    return out;
  }
  const double along = ds.dot(axis) / sMax;  // normalised displacement along the axis
  const Vec3 dsPerp = ds - ds.dot(axis) * axis;
  double f = q.dot(axis) / muP;               // normalised spring force along the axis
  const Vec3 qPerp = q - q.dot(axis) * axis;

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
  const Vec3 damping = 2.0 * p.tangentialDampingRatio * std::sqrt(k.effectiveMass * kt) * vt;
  Vec3 ft = -q - damping;

  // Coulomb limit: static while sticking, dynamic once sliding.
  const double stick = p.staticFriction * coulomb;
  const double slide = p.dynamicFriction * coulomb;
  const double limit = history.state == TangentialHistory::Sliding ? slide : stick;
  const double ftMag = ft.norm();
  if (slipped || ftMag > limit) {
    // gross sliding: Coulomb's mu_d F_n along the trial force (the exhausted spring included)
    if (ftMag > 0.0) ft *= slide / ftMag;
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

}  // namespace idem::contact
