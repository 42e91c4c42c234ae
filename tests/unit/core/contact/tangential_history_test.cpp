// Tests of the `tangential history` law (hertzHistory): LIGGGHTS's incremental linear spring
// k_t = 8 G* sqrt(R* s_n), its dashpot and its Coulomb cap, with values computed by hand.
//
// The numbers: E = 8 MPa and nu = 0 for both bodies, so G = E/2, G* = 1/(2/G + 2/G) = E/8 =
// 1 MPa and E* = E/2 = 4 MPa; R* = 1 cm and s_n = 1 um give sqrt(R* s_n) = 1e-4 m, hence
//   k_t = 8 G* sqrt(R* s_n) = 800 N/m,  k_n = 4/3 E* sqrt(R* s_n) = 1600/3 N/m,
//   F_n = k_n s_n = 1.6e-3/3 N (no normal motion), mu F_n = 0.8e-3/3 N with mu = 0.5.
#include <gtest/gtest.h>

#include <cmath>

#include "idem/contact/hertz_mindlin.h"

using namespace idem::contact;

namespace {

constexpr double kE = 8.0e6, kOverlap = 1.0e-6, kRadius = 1.0e-2, kMass = 1.0e-3;
constexpr double kKt = 800.0;                 // 8 G* sqrt(R* s_n)
constexpr double kFn = 1600.0 / 3.0 * 1e-6;   // k_n s_n
constexpr double kMu = 0.5;

PairParameters params(double e = 1.0, double mu = kMu) {
  const Material m{kE, 0.0};
  return makePairParameters(m, m, e, mu, mu, RestitutionMapping::Tsuji, false);
}

ContactKinematics kinematics(const Vec3& normal, const Vec3& relativeVelocity) {
  ContactKinematics k;
  k.overlap = kOverlap;
  k.normal = normal;
  k.relativeVelocity = relativeVelocity;
  k.equivalentRadius = kRadius;
  k.effectiveMass = kMass;
  return k;
}

void expectVec(const Vec3& got, const Vec3& want, double tol) {
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(got[d], want[d], tol) << "component " << d;
}

}  // namespace

TEST(TangentialHistoryLaw, ShearModulusIsLiggghtsGeff) {
  const Material a{7.0e10, 0.33}, b{4.0e10, 0.25};
  const auto p = makePairParameters(a, b, 0.5, 0.3, 0.3, RestitutionMapping::Tsuji, false);
  const double ga = 7.0e10 / (2 * 1.33), gb = 4.0e10 / (2 * 1.25);
  const double want = 1.0 / ((2 - 0.33) / ga + (2 - 0.25) / gb);  // Mindlin 1949
  EXPECT_NEAR(p.shearModulus, want, 1e-14 * want);
  EXPECT_NEAR(params().shearModulus, 1.0e6, 1e-9);  // the hand numbers above
}

TEST(TangentialHistoryLaw, SpringIncrement) {
  // v_t = 1 mm/s along x for dt = 0.1 ms: s = 1e-7 m, F_t = -k_t s = -8e-5 N (< mu F_n).
  const auto r = hertzHistory(kinematics(Vec3::UnitZ(), Vec3(1e-3, 0, 0)), params(), Vec3::Zero(),
                              1e-4, true);
  EXPECT_NEAR(r.normalForceMagnitude, kFn, 1e-15);
  expectVec(r.normalForce, Vec3(0, 0, kFn), 1e-15);
  expectVec(r.history.springForce, Vec3(1e-7, 0, 0), 1e-20);
  expectVec(r.tangentialForce, Vec3(-8e-5, 0, 0), 1e-17);
  EXPECT_FALSE(r.sliding);
  // the rest of the 9-double record stays zero (the record is only the shear displacement)
  double record[TangentialHistory::kSize];
  r.history.toArray(record);
  for (int d = 3; d < TangentialHistory::kSize; ++d) EXPECT_EQ(record[d], 0.0);
  // a second step adds the same increment to the stored displacement
  const auto r2 = hertzHistory(kinematics(Vec3::UnitZ(), Vec3(1e-3, 0, 0)), params(),
                               r.history.springForce, 1e-4, true);
  expectVec(r2.history.springForce, Vec3(2e-7, 0, 0), 1e-20);
  expectVec(r2.tangentialForce, Vec3(-1.6e-4, 0, 0), 1e-17);
}

TEST(TangentialHistoryLaw, Dashpot) {
  // e = 0.5: eta = -ln e / sqrt(pi^2 + ln^2 e); gamma_t = 2 sqrt(5/6) eta sqrt(k_t m*), applied
  // to v_t while sticking: F_t = -k_t s - gamma_t v_t.
  const double lnE = std::log(0.5), pi = 3.14159265358979323846;
  const double eta = -lnE / std::sqrt(pi * pi + lnE * lnE);
  const double gamma = 2.0 * std::sqrt(5.0 / 6.0) * eta * std::sqrt(kKt * kMass);
  const auto r = hertzHistory(kinematics(Vec3::UnitZ(), Vec3(0, 1e-3, 0)), params(0.5),
                              Vec3::Zero(), 1e-4, true);
  expectVec(r.tangentialForce, Vec3(0, -8e-5 - gamma * 1e-3, 0), 1e-17);
  // tangential_damping off is tangentialDampingRatio 0: the spring alone
  auto p = params(0.5);
  p.tangentialDampingRatio = 0.0;
  const auto r0 = hertzHistory(kinematics(Vec3::UnitZ(), Vec3(0, 1e-3, 0)), p, Vec3::Zero(), 1e-4, true);
  expectVec(r0.tangentialForce, Vec3(0, -8e-5, 0), 1e-17);
}

TEST(TangentialHistoryLaw, RotationIntoTangentPlane) {
  // The stored s = (1e-7, 0, 0) when the normal has turned to (0.6, 0, 0.8): the normal
  // component s.n = 0.6e-7 is removed, s = (0.64e-7, 0, -0.48e-7), |s| = 0.8e-7 (LIGGGHTS does
  // not restore the length), F_t = -k_t s.
  const Vec3 n(0.6, 0.0, 0.8);
  const auto r = hertzHistory(kinematics(n, Vec3::Zero()), params(), Vec3(1e-7, 0, 0), 1e-4, true);
  expectVec(r.history.springForce, Vec3(0.64e-7, 0, -0.48e-7), 1e-21);
  EXPECT_NEAR(r.history.springForce.norm(), 0.8e-7, 1e-21);
  expectVec(r.tangentialForce, Vec3(-5.12e-5, 0, 3.84e-5), 1e-17);
  EXPECT_NEAR(r.tangentialForce.dot(n), 0.0, 1e-19);
  // the increment is added before the projection: v = (1e-3, 0, 0) at this normal has the
  // tangential part v - (v.n) n = (0.64e-3, 0, -0.48e-3), i.e. another (0.64e-7, 0, -0.48e-7)
  const auto r2 = hertzHistory(kinematics(n, Vec3(1e-3, 0, 0)), params(), Vec3(1e-7, 0, 0), 1e-4, true);
  expectVec(r2.history.springForce, Vec3(1.28e-7, 0, -0.96e-7), 1e-21);
  // setup evaluation (no history update): the stored s as it is, neither moved nor projected
  const auto r3 = hertzHistory(kinematics(n, Vec3(1e-3, 0, 0)), params(), Vec3(1e-7, 0, 0), 1e-4, false);
  expectVec(r3.history.springForce, Vec3(1e-7, 0, 0), 0.0);
  expectVec(r3.tangentialForce, Vec3(-8e-5, 0, 0), 1e-17);
}

TEST(TangentialHistoryLaw, CoulombCap) {
  // s = (1e-6, 0, 0): k_t |s| = 8e-4 N > mu F_n = 0.8e-3/3 N. F_t = -mu F_n x, and the spring
  // is shortened to the cap: s = mu F_n / k_t = 1/3 um. The dashpot is dropped while sliding.
  const double cap = kMu * kFn;
  for (double e : {1.0, 0.5}) {
    const auto r = hertzHistory(kinematics(Vec3::UnitZ(), Vec3(0, 0, 0)), params(e), Vec3(1e-6, 0, 0),
                                1e-4, true);
    EXPECT_TRUE(r.sliding);
    expectVec(r.tangentialForce, Vec3(-cap, 0, 0), 1e-18);
    expectVec(r.history.springForce, Vec3(cap / kKt, 0, 0), 1e-21);
    EXPECT_NEAR(cap / kKt, 1.0e-6 / 3.0, 1e-21);
  }
  // sliding with a velocity across the spring: the force stays on the spring's direction,
  // magnitude mu F_n exactly (no dashpot)
  const auto r = hertzHistory(kinematics(Vec3::UnitZ(), Vec3(0, 1e-3, 0)), params(0.5),
                              Vec3(1e-6, 0, 0), 1e-4, true);
  EXPECT_NEAR(r.tangentialForce.norm(), cap, 1e-18);
  const Vec3 s(1e-6, 1e-7, 0);
  expectVec(r.tangentialForce, -cap * s.normalized(), 1e-18);
  // the cap is mu |F_n| with the total normal force, also when the dashpot makes it negative
  // (limitForce off): a fast separation, e = 0.5
  auto k = kinematics(Vec3::UnitZ(), Vec3(0, 0, 10.0));
  const auto rs = hertzHistory(k, params(0.5), Vec3(1e-2, 0, 0), 1e-4, true);
  ASSERT_LT(rs.normalForceMagnitude, 0.0);
  EXPECT_TRUE(rs.sliding);
  EXPECT_NEAR(rs.tangentialForce.norm(), kMu * std::abs(rs.normalForceMagnitude), 1e-14);
  // no friction: no tangential force, no spring
  const auto rf = hertzHistory(kinematics(Vec3::UnitZ(), Vec3(1e-3, 0, 0)), params(1.0, 0.0),
                               Vec3(1e-6, 0, 0), 1e-4, true);
  expectVec(rf.tangentialForce, Vec3::Zero(), 0.0);
  expectVec(rf.history.springForce, Vec3::Zero(), 0.0);
}

TEST(TangentialHistoryLaw, DispatchKeepsMindlinDeresiewiczBitIdentical) {
  // contactLaw(MindlinDeresiewicz) is hertzMindlin on the same record, to the bit.
  const Material glass{4.8e10, 0.2};
  const auto p = makePairParameters(glass, glass, 0.6, 0.3, 0.25, RestitutionMapping::Tsuji, false);
  ContactKinematics k = kinematics(Vec3(0.6, 0, 0.8), Vec3(0.3, -0.2, -0.1));
  TangentialHistory h;
  h.springForce = Vec3(1e-3, 2e-3, -1e-3);
  h.turningAxis = Vec3(0, 1, 0);
  h.turningForce = 0.4;
  h.reversalForce = 0.1;
  h.state = TangentialHistory::Unloading;
  double record[TangentialHistory::kSize];
  h.toArray(record);
  // A step: hertzMindlin over dt. A run's setup (no update): the force of the stored spring
  // (no increment: dt 0) and the record handed back unchanged.
  for (bool update : {true, false}) {
    const auto a = hertzMindlin(k, p, h, update ? 1e-6 : 0.0);
    const auto b = contactLaw(TangentialLaw::MindlinDeresiewicz, k, p, record, 1e-6, update);
    for (int d = 0; d < 3; ++d) {
      EXPECT_EQ(a.normalForce[d], b.normalForce[d]);
      EXPECT_EQ(a.tangentialForce[d], b.tangentialForce[d]);
    }
    double ra[TangentialHistory::kSize], rb[TangentialHistory::kSize];
    (update ? a.history : h).toArray(ra);
    b.history.toArray(rb);
    for (int d = 0; d < TangentialHistory::kSize; ++d) EXPECT_EQ(ra[d], rb[d]);
  }
  // and History reads the first three doubles of the record as the shear displacement
  const auto c = contactLaw(TangentialLaw::History, k, p, record, 1e-6, false);
  const auto d = hertzHistory(k, p, h.springForce, 1e-6, false);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(c.tangentialForce[i], d.tangentialForce[i]);
}
