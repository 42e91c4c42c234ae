// Tests of the twisting friction of a contact patch (twisting.h, (T1)-(T3)), with values
// computed by hand from the formulas' sources (Hertz circle, uniform disc, Coulomb, the
// Mindlin stiffness) rather than from the implementation.
//
// The numbers: E = 8 MPa, nu = 0 for both bodies, so E* = 4 MPa, G* = 1 MPa, poissonFactor 1;
// R* = 1 cm and s_n = 1 um give a_H = sqrt(R* s_n) = 1e-4 m and k_t = 8 G* a_H = 800 N/m.
#include <gtest/gtest.h>

#include <cmath>

#include "idem/constants.h"
#include "idem/contact/twisting.h"

using namespace idem::contact;
using idem::kPi;

namespace {

constexpr double kE = 8.0e6, kOverlap = 1.0e-6, kRadius = 1.0e-2, kMass = 1.0e-3, kMu = 0.5;
constexpr double kHertzRadius = 1.0e-4;  // sqrt(R* s_n)
constexpr double kKt = 800.0;            // 8 G* a_H
constexpr double kFn = 0.1;              // a normal force [N] given to the law

PairParameters params(double mu = kMu, double e = 0.5) {
  const Material m{kE, 0.0};
  return makePairParameters(m, m, e, mu, mu, RestitutionMapping::Tsuji, false);
}

ContactKinematics kinematics(double twistRate) {
  ContactKinematics k;
  k.overlap = kOverlap;
  k.normal = Vec3::UnitZ();
  k.equivalentRadius = kRadius;
  k.effectiveMass = kMass;
  k.twistRate = twistRate;
  return k;
}

}  // namespace

TEST(Twisting, APointContactIsTheHertzCircle) {
  const TwistingPatch p = twistingPatch(kOverlap, kRadius, 0.0);
  EXPECT_NEAR(p.frictionRadius, 3.0 * kPi / 16.0 * kHertzRadius, 1e-18);  // Lubkin's slip moment
  EXPECT_NEAR(p.gyrationSquared, 0.5 * kHertzRadius * kHertzRadius, 1e-22);
  // a polygon smaller than the Hertz circle does not shrink the patch
  const TwistingPatch q = twistingPatch(kOverlap, kRadius, 0.5 * kPi * kHertzRadius * kHertzRadius);
  EXPECT_DOUBLE_EQ(q.frictionRadius, p.frictionRadius);
}

TEST(Twisting, AFaceIsTheUniformDiscOfItsArea) {
  const double side = 4e-3, area = side * side;  // a square face, far larger than the Hertz circle
  const TwistingPatch p = twistingPatch(kOverlap, kRadius, area);
  const double a = side / std::sqrt(kPi);  // the disc of the same area
  EXPECT_NEAR(p.frictionRadius, 2.0 / 3.0 * a, 1e-15);
  EXPECT_NEAR(p.gyrationSquared, 0.5 * a * a, 1e-18);
  // Coulomb radius of a uniformly loaded square, (sqrt 2 + ln(1 + sqrt 2))/6 side: the disc is
  // within 2 % of it
  const double square = (std::sqrt(2.0) + std::log(1.0 + std::sqrt(2.0))) / 6.0 * side;
  EXPECT_NEAR(p.frictionRadius / square, 1.0, 0.02);
}

TEST(Twisting, ASpinningContactSlipsWithTheCoulombMomentOfItsPatch) {
  const double area = 1e-5;
  const double limit = kMu * kFn * 2.0 / 3.0 * std::sqrt(area / kPi);  // (T1)
  for (double rate : {50.0, -50.0}) {
    const TwistingMoment t = twistingMoment(kinematics(rate), params(), kFn, area, 0.0, 1e-3, true);
    EXPECT_TRUE(t.sliding);
    EXPECT_NEAR(t.moment, rate > 0 ? -limit : limit, 1e-15 * limit);  // against the spin
    const double stiffness = kKt * 0.5 * area / kPi;                     // (T2)
    EXPECT_NEAR(t.twist, -t.moment / stiffness, 1e-12 * std::abs(t.twist));
  }
}

TEST(Twisting, BelowTheLimitTheTwistIsAnElasticSpringWithItsDashpot) {
  const double rate = 1e-3, dt = 1e-5, theta0 = 2e-9;
  const PairParameters p = params();
  const TwistingMoment t = twistingMoment(kinematics(rate), p, kFn, 0.0, theta0, dt, true);
  ASSERT_FALSE(t.sliding);
  const double aJ2 = 0.5 * kHertzRadius * kHertzRadius;
  const double eta = -std::log(0.5) / std::sqrt(kPi * kPi + std::log(0.5) * std::log(0.5));  // eq. 13
  const double theta = theta0 + rate * dt;
  const double want = -kKt * aJ2 * theta - 2.0 * eta * std::sqrt(kMass * kKt) * aJ2 * rate;
  EXPECT_NEAR(t.twist, theta, 1e-24);
  EXPECT_NEAR(t.moment, want, 1e-12 * std::abs(want));
}

TEST(Twisting, NoFrictionOrNoLoadGivesNoMomentAndNoMemory) {
  for (const auto& [mu, fn] : {std::pair{0.0, kFn}, std::pair{kMu, 0.0}, std::pair{kMu, -kFn}}) {
    const TwistingMoment t = twistingMoment(kinematics(10.0), params(mu), fn, 1e-5, 1e-3, 1e-4, true);
    EXPECT_EQ(t.moment, 0.0);
    EXPECT_EQ(t.twist, 0.0);
  }
}

TEST(Twisting, TheSetupEvaluationDoesNotAdvanceTheTwist) {
  const TwistingMoment t = twistingMoment(kinematics(1.0), params(), kFn, 0.0, 1e-9, 1e-3, false);
  EXPECT_EQ(t.twist, 1e-9);
}

TEST(Twisting, ContactStepOffIsTheTangentialLawAlone) {
  const PairParameters p = params();
  ContactKinematics k = kinematics(3.0);
  k.relativeVelocity = Vec3(0.01, 0.0, -0.02);
  double a[10] = {0}, b[10] = {0};
  b[9] = 7.0;  // not touched without twisting
  const ContactForce want = contactLaw(TangentialLaw::MindlinDeresiewicz, k, p, a, 1e-5, true);
  double moment = 1.0;
  const ContactForce got =
      contactStep(TangentialLaw::MindlinDeresiewicz, TwistingModel::Off, k, 1e-5, p, b, 1e-5, true, moment);
  EXPECT_EQ(moment, 0.0);
  EXPECT_EQ(b[9], 7.0);
  for (int d = 0; d < 3; ++d) EXPECT_EQ(got.tangentialForce[d], want.tangentialForce[d]);
  EXPECT_EQ(got.normalForceMagnitude, want.normalForceMagnitude);
  double c[10] = {0};
  contactStep(TangentialLaw::MindlinDeresiewicz, TwistingModel::Patch, k, 1e-5, p, c, 1e-5, true, moment);
  EXPECT_LT(moment, 0.0);  // against the spin
  EXPECT_NE(c[9], 0.0);
  EXPECT_EQ(lawRecordSize(TwistingModel::Off), TangentialHistory::kSize);
  EXPECT_EQ(lawRecordSize(TwistingModel::Patch), TangentialHistory::kSize + 1);
}
