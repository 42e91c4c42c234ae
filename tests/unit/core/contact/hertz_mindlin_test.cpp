// Tests of the Hertz–Mindlin–Deresiewicz law against theory: Hertz impact (Johnson 1985),
// Mindlin's tangential stiffness, the closed form of eq. 11, Masing's rule, Coulomb's limit.
#include "idem/contact/hertz_mindlin.h"
#include "idem/constants.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace idem::contact;

namespace {

using idem::kPi;

PairParameters glassPair(double e = 1.0, double mu = 0.3) {
  const Material glass{4.8e10, 0.2};
  return makePairParameters(glass, glass, e, mu, mu, RestitutionMapping::Tsuji, false);
}

// Head-on impact of two bodies with the law, velocity Verlet as in LIGGGHTS's nve/sphere.
struct ImpactResult {
  double maxOverlap = 0, maxForce = 0, duration = 0, reboundSpeed = 0;
  bool finite = true;
};
ImpactResult headOnImpact(const PairParameters& p, double rStar, double mStar, double v0, double dt) {
  ImpactResult r;
  double s = 0.0, rate = v0;  // overlap and its rate, one-body reduced problem
  double force = 0.0;
  double t = 0.0;
  for (long step = 0; step < 100000000; ++step) {
    rate -= 0.5 * dt * force / mStar;
    s += dt * rate;
    t += dt;
    force = s > 0.0 ? hertzNormalForce(s, rate, rStar, mStar, p) : 0.0;
    rate -= 0.5 * dt * force / mStar;
    if (!std::isfinite(s) || !std::isfinite(rate)) {
      r.finite = false;
      return r;
    }
    r.maxOverlap = std::max(r.maxOverlap, s);
    r.maxForce = std::max(r.maxForce, force);
    if (s <= 0.0 && step > 0) {
      r.duration = t;
      r.reboundSpeed = -rate;
      return r;
    }
  }
  r.finite = false;
  return r;
}

}  // namespace

TEST(HertzMindlinLaw, ReducedModulusAndEquivalentRadius) {
  const Material a{7.0e10, 0.33}, b{4.0e10, 0.35};
  EXPECT_NEAR(reducedModulus(a, b), 1.0 / ((1 - 0.33 * 0.33) / 7e10 + (1 - 0.35 * 0.35) / 4e10), 1.0);
  // eq. 10 with L = 2r is r_i r_j / (r_i + r_j)
  EXPECT_DOUBLE_EQ(equivalentRadius(0.02, 0.02), 0.005);
  EXPECT_DOUBLE_EQ(equivalentRadius(0.02, std::numeric_limits<double>::infinity()), 0.01);
  EXPECT_DOUBLE_EQ(effectiveMass(2.0, std::numeric_limits<double>::infinity()), 2.0);
}

TEST(HertzMindlinLaw, ElasticImpactMatchesHertzTheory) {
  // Johnson (1985) sec. 11.4: s_max = (15 m* v^2 / (16 E* sqrt(R*)))^{2/5},
  // F_max = 4/3 E* sqrt(R*) s_max^{3/2}, t_c = 2.868 (m*^2 / (R* E*^2 v))^{1/5}.
  const PairParameters p = glassPair();
  const double rStar = 0.005, mStar = 0.5 * 2800 * 4.0 / 3.0 * kPi * std::pow(0.01, 3), v = 10.0;
  const double eStar = p.reducedModulus;
  const double sMax = std::pow(15.0 * mStar * v * v / (16.0 * eStar * std::sqrt(rStar)), 0.4);
  const double fMax = 4.0 / 3.0 * eStar * std::sqrt(rStar) * std::pow(sMax, 1.5);
  const double tC = 2.868265699 * std::pow(mStar * mStar / (rStar * eStar * eStar * v), 0.2);
  const ImpactResult r = headOnImpact(p, rStar, mStar, v, tC / 20000.0);
  ASSERT_TRUE(r.finite);
  EXPECT_NEAR(r.maxOverlap / sMax, 1.0, 1e-4);
  EXPECT_NEAR(r.maxForce / fMax, 1.0, 1e-4);
  EXPECT_NEAR(r.duration / tC, 1.0, 1e-3);
  EXPECT_NEAR(r.reboundSpeed / v, 1.0, 1e-6);  // energy is conserved without damping
}

TEST(HertzMindlinLaw, TsujiMappingIsEq13) {
  for (double e : {0.1, 0.3, 0.5, 0.9}) {
    const double lnE = std::log(e);
    EXPECT_DOUBLE_EQ(tsujiDampingRatio(e), -lnE / std::sqrt(kPi * kPi + lnE * lnE));
  }
  EXPECT_EQ(tsujiDampingRatio(1.0), 0.0);
  EXPECT_THROW(tsujiDampingRatio(0.0), std::invalid_argument);
  EXPECT_THROW(tsujiDampingRatio(1.5), std::invalid_argument);
}

TEST(HertzMindlinLaw, ExactMappingGivesRequestedRestitutionInAnImpact) {
  // The restitution is checked by an independent time-stepped impact, not by the solver itself.
  const Material glass{4.8e10, 0.2};
  for (double e : {0.2, 0.5, 0.8, 0.95}) {
    for (bool clamp : {false, true}) {
      PairParameters p =
          makePairParameters(glass, glass, e, 0.0, 0.0, RestitutionMapping::Exact, clamp);
      const double rStar = 0.005, mStar = 0.01;
      const double tC = 2.868 * std::pow(mStar * mStar / (rStar * std::pow(p.reducedModulus, 2) * 1.0), 0.2);
      const ImpactResult r = headOnImpact(p, rStar, mStar, 1.0, tC / 20000.0);
      ASSERT_TRUE(r.finite);
      EXPECT_NEAR(r.reboundSpeed, e, 2e-3 * e) << "e=" << e << " clamp=" << clamp;
    }
  }
}

TEST(HertzMindlinLaw, RestitutionDoesNotDependOnSpeed) {
  // The s^{1/4} dashpot makes e a function of eta only (the reason eq. 5 must read s^{1/4}).
  const PairParameters p = glassPair(0.5);
  const double rStar = 0.005, mStar = 0.01;
  double first = -1;
  for (double v : {0.01, 0.3, 10.0}) {
    const double tC = 2.868 * std::pow(mStar * mStar / (rStar * std::pow(p.reducedModulus, 2) * v), 0.2);
    const ImpactResult r = headOnImpact(p, rStar, mStar, v, tC / 20000.0);
    const double e = r.reboundSpeed / v;
    if (first < 0) first = e;
    EXPECT_NEAR(e, first, 1e-3);
    EXPECT_NEAR(e, hertzRestitution(p.dampingRatio, false), 1e-3);
  }
}

namespace {
// Drive a contact at constant overlap with a prescribed tangential displacement history.
struct TangentialDriver {
  PairParameters p;
  ContactKinematics k;
  TangentialHistory h;
  double dt = 1e-6;
  double s = 0.0;  // tangential displacement along x
  ContactForce last;
  void moveTo(double target, int steps) {
    const double v = (target - s) / (steps * dt);
    k.relativeVelocity = Vec3(v, 0, 0);
    for (int n = 0; n < steps; ++n) {
      last = hertzMindlin(k, p, h, dt);
      h = last.history;
      s += v * dt;
    }
  }
  double force() const { return -last.tangentialForce.x(); }  // along +s
};

TangentialDriver makeDriver(double mu) {
  TangentialDriver d;
  d.p = glassPair(1.0, mu);  // e = 1: no dashpot, the spring alone
  d.k.overlap = 1e-5;
  d.k.normal = Vec3::UnitZ();
  d.k.equivalentRadius = 0.005;
  d.k.effectiveMass = 0.01;
  return d;
}
}  // namespace

TEST(HertzMindlinLaw, MonotonicLoadingFollowsEq11) {
  TangentialDriver d = makeDriver(0.3);
  const double fn = hertzNormalForce(d.k.overlap, 0.0, d.k.equivalentRadius, 0.01, d.p);
  const double sMax = maxTangentialDisplacement(d.k.overlap, 0.3, d.p);  // eq. 14
  for (double frac : {0.1, 0.4, 0.7, 0.95}) {
    d.moveTo(frac * sMax, 4000);
    const double zeta = 1.0 - frac;  // eq. 12
    const double expected = 0.3 * fn * (1.0 - std::pow(zeta, 1.5));  // eq. 11, elastic part
    EXPECT_NEAR(d.force() / expected, 1.0, 2e-3) << "s/s_max = " << frac;
  }
  d.moveTo(1.5 * sMax, 4000);
  EXPECT_NEAR(d.force(), 0.3 * fn, 1e-9 * fn);  // Coulomb limit
  EXPECT_TRUE(d.last.sliding);
}

TEST(HertzMindlinLaw, InitialStiffnessIsMindlins8GStarA) {
  const Material glass{4.8e10, 0.2};
  const PairParameters p = glassPair();
  const double G = glass.youngsModulus / (2.0 * (1.0 + glass.poissonsRatio));
  const double gStar = 1.0 / (2.0 * (2.0 - glass.poissonsRatio) / G);
  const double overlap = 1e-5, rStar = 0.005;
  const double a = std::sqrt(rStar * overlap);
  EXPECT_NEAR(initialTangentialStiffness(overlap, rStar, p) / (8.0 * gStar * a), 1.0, 1e-12);
}

TEST(HertzMindlinLaw, MasingLoopClosesAndDissipatesTheClosedFormEnergy) {
  // Cycle s: 0 -> s1 -> -s1 -> s1 and compare the incremental law with Masing's closed-form
  // branches F_u(s) = F1 - 2 mu P [1 - (1 - (s1 - s)/(2 s_max))^{3/2}].
  TangentialDriver d = makeDriver(0.3);
  const double fn = hertzNormalForce(d.k.overlap, 0.0, d.k.equivalentRadius, 0.01, d.p);
  const double muP = 0.3 * fn;
  const double sMax = maxTangentialDisplacement(d.k.overlap, 0.3, d.p);
  const double s1 = 0.5 * sMax;
  auto virgin = [&](double s) { return muP * (1.0 - std::pow(1.0 - s / sMax, 1.5)); };
  const double f1 = virgin(s1);
  auto unload = [&](double s) { return f1 - 2.0 * muP * (1.0 - std::pow(1.0 - (s1 - s) / (2 * sMax), 1.5)); };
  auto reload = [&](double s) { return -f1 + 2.0 * muP * (1.0 - std::pow(1.0 - (s + s1) / (2 * sMax), 1.5)); };

  const int n = 20000;
  d.moveTo(s1, n);
  EXPECT_NEAR(d.force() / f1, 1.0, 1e-3);
  double work = 0.0;  // work done on the spring over the closed cycle s1 -> -s1 -> s1
  auto step = [&](double target, auto expected) {
    const double ds = (target - d.s) / n;
    for (int i = 0; i < n; ++i) {
      const double before = d.force();
      d.moveTo(d.s + ds, 1);
      work += 0.5 * (before + d.force()) * ds;
      if (i % 5000 == 4999) EXPECT_NEAR(d.force(), expected(d.s), 2e-3 * muP) << "s=" << d.s;
    }
  };
  step(-s1, unload);
  EXPECT_NEAR(d.force(), -f1, 2e-3 * muP);  // Masing: the unloading branch ends at -F1
  step(s1, reload);
  EXPECT_NEAR(d.force(), f1, 2e-3 * muP);  // the loop closes
  // Closed-form loop area by quadrature of the two branches (independent of the integrator).
  double area = 0.0;
  const int m = 200000;
  for (int i = 0; i < m; ++i) {
    const double s = -s1 + (i + 0.5) * 2 * s1 / m;
    area += (reload(s) - unload(s)) * 2 * s1 / m;
  }
  EXPECT_GT(area, 0.0);
  EXPECT_NEAR(work / area, 1.0, 1e-3);  // work put into the spring = loop area (hysteresis)
}

TEST(HertzMindlinLaw, GrossSlidingOpposesSlipWithMuFn) {
  const PairParameters p = glassPair(0.5, 0.4);
  ContactKinematics k;
  k.overlap = 2e-6;
  k.normal = Vec3(0, 0, 1);
  k.equivalentRadius = 0.005;
  k.effectiveMass = 0.01;
  k.relativeVelocity = Vec3(3.0, -4.0, -0.01);
  TangentialHistory h;
  ContactForce f;
  for (int i = 0; i < 1000; ++i) {
    f = hertzMindlin(k, p, h, 1e-7);
    h = f.history;
  }
  ASSERT_TRUE(f.sliding);
  EXPECT_NEAR(f.tangentialForce.norm(), 0.4 * f.normalForceMagnitude, 1e-9 * f.normalForceMagnitude);
  const Vec3 slip = Vec3(3.0, -4.0, 0.0).normalized();
  EXPECT_NEAR(f.tangentialForce.normalized().dot(slip), -1.0, 1e-9);
  EXPECT_NEAR(f.tangentialForce.dot(k.normal), 0.0, 1e-9 * f.tangentialForce.norm());
}

TEST(HertzMindlinLaw, ZeroAndHugeFriction) {
  ContactKinematics k;
  k.overlap = 1e-6;
  k.equivalentRadius = 0.005;
  k.effectiveMass = 0.01;
  k.relativeVelocity = Vec3(1.0, 0.0, -0.1);
  const ContactForce none = hertzMindlin(k, glassPair(0.5, 0.0), {}, 1e-7);
  EXPECT_EQ(none.tangentialForce.norm(), 0.0);
  TangentialHistory h;
  for (int i = 0; i < 100; ++i) {
    const ContactForce big = hertzMindlin(k, glassPair(0.5, 10.0), h, 1e-7);
    h = big.history;
    ASSERT_TRUE(big.tangentialForce.allFinite());
    EXPECT_LE(big.tangentialForce.norm(), 10.0 * std::max(big.normalForceMagnitude, 0.0) * (1 + 1e-12));
  }
}

TEST(HertzMindlinLaw, TinyOverlapIsFinite) {
  for (double rel : {1e-12, 1e-15}) {
    ContactKinematics k;
    k.overlap = rel * 0.005;
    k.equivalentRadius = 0.005;
    k.effectiveMass = 0.01;
    k.relativeVelocity = Vec3(0.5, 0.2, -1.0);
    const ContactForce f = hertzMindlin(k, glassPair(0.3, 0.5), {}, 1e-7);
    EXPECT_TRUE(f.normalForce.allFinite());
    EXPECT_TRUE(f.tangentialForce.allFinite());
    EXPECT_GE(f.normalForceMagnitude, 0.0);
  }
}

TEST(HertzMindlinLaw, HistoryRoundTripsThroughArray) {
  TangentialHistory h;
  h.springForce = Vec3(1, 2, 3);
  h.turningAxis = Vec3(0, 1, 0);
  h.turningForce = 0.4;
  h.reversalForce = -0.2;
  h.state = TangentialHistory::Reloading;
  double a[TangentialHistory::kSize];
  h.toArray(a);
  const TangentialHistory g = TangentialHistory::fromArray(a);
  EXPECT_EQ(g.springForce, h.springForce);
  EXPECT_EQ(g.turningAxis, h.turningAxis);
  EXPECT_EQ(g.turningForce, h.turningForce);
  EXPECT_EQ(g.reversalForce, h.reversalForce);
  EXPECT_EQ(g.state, h.state);
}

TEST(HertzMindlinLaw, RejectsImpossibleParameters) {
  const Material ok{1e7, 0.3};
  EXPECT_THROW(makePairParameters({-1, 0.3}, ok, 0.5, 0.3, 0.3, RestitutionMapping::Tsuji, false),
               std::invalid_argument);
  EXPECT_THROW(makePairParameters({1e7, 0.6}, ok, 0.5, 0.3, 0.3, RestitutionMapping::Tsuji, false),
               std::invalid_argument);
  EXPECT_THROW(makePairParameters(ok, ok, 0.5, -0.1, 0.0, RestitutionMapping::Tsuji, false),
               std::invalid_argument);
  EXPECT_THROW(makePairParameters(ok, ok, 0.5, 0.3, 0.5, RestitutionMapping::Tsuji, false),
               std::invalid_argument);
  EXPECT_THROW(makePairParameters(ok, ok, 0.0, 0.3, 0.3, RestitutionMapping::Tsuji, false),
               std::invalid_argument);
}

TEST(HertzMindlinLaw, CubeRootMatchesLibmToAFewUlp) {
  // Against std::cbrt over [0, 1], from 1 down to 1e-300 (log-uniform) and near 0 and 1.
  double worst = 0.0;
  for (int k = 0; k <= 200000; ++k) {
    const double x = std::pow(10.0, -300.0 * k / 200000.0);
    for (double v : {x, 1.0 - x * 1e-3}) {
      const double ref = std::cbrt(v);
      worst = std::max(worst, std::abs(cubeRootOfUnitInterval(v) - ref) / ref);
    }
  }
  EXPECT_LE(worst, 4 * std::numeric_limits<double>::epsilon());
  EXPECT_EQ(cubeRootOfUnitInterval(0.0), 0.0);
  EXPECT_EQ(cubeRootOfUnitInterval(-1e-3), 0.0);
  EXPECT_DOUBLE_EQ(cubeRootOfUnitInterval(1.0), 1.0);
  EXPECT_DOUBLE_EQ(cubeRootOfUnitInterval(0.125), 0.5);
}
