// Torque-free rigid-body rotation: NO_SQUISH against conservation laws and against an
// independent reference (RK4 on Euler's equations with a 100x smaller step).
#include "idem/rigid/rigid_body.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace idem::rigid;

namespace {

// Reference: Euler's equations in the body frame, I w' = (I w) x w, and q' = 1/2 q (0, w_body),
// by classical RK4.
struct Reference {
  Vec3 moments;
  Vec3 wBody;
  Quat q;
  void step(double h) {
    auto f = [&](const Vec3& w) {
      const Vec3 l = moments.cwiseProduct(w);
      return Vec3(l.cross(w).cwiseQuotient(moments));
    };
    auto g = [&](const Quat& qq, const Vec3& w) {
      Quat dq = qq * Quat(0.0, w.x(), w.y(), w.z());
      return Eigen::Vector4d(0.5 * dq.w(), 0.5 * dq.x(), 0.5 * dq.y(), 0.5 * dq.z());
    };
    auto add = [](const Quat& qq, const Eigen::Vector4d& d, double s) {
      return Quat(qq.w() + s * d[0], qq.x() + s * d[1], qq.y() + s * d[2], qq.z() + s * d[3]);
    };
    const Vec3 k1 = f(wBody);
    const Eigen::Vector4d m1 = g(q, wBody);
    const Vec3 w2 = wBody + 0.5 * h * k1;
    const Quat q2 = add(q, m1, 0.5 * h);
    const Vec3 k2 = f(w2);
    const Eigen::Vector4d m2 = g(q2, w2);
    const Vec3 w3 = wBody + 0.5 * h * k2;
    const Quat q3 = add(q, m2, 0.5 * h);
    const Vec3 k3 = f(w3);
    const Eigen::Vector4d m3 = g(q3, w3);
    const Vec3 w4 = wBody + h * k3;
    const Quat q4 = add(q, m3, h);
    const Vec3 k4 = f(w4);
    const Eigen::Vector4d m4 = g(q4, w4);
    wBody += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    q = add(q, (m1 + 2 * m2 + 2 * m3 + m4) / 6.0, h).normalized();
  }
};

}  // namespace

TEST(RigidBody, AngularVelocityAndMomentumAreInverse) {
  const Quat q = Quat(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()));
  const Vec3 moments(1.0, 2.5, 4.0);
  const Vec3 w(0.3, -1.2, 2.0);
  const Vec3 l = angularMomentum(q, moments, w);
  EXPECT_LT((angularVelocity(q, moments, l) - w).norm(), 1e-12);
  // Energy 1/2 w.L equals 1/2 sum I_k w_body,k^2
  const Vec3 wb = q.toRotationMatrix().transpose() * w;
  EXPECT_NEAR(rotationalEnergy(q, moments, l), 0.5 * moments.dot(wb.cwiseProduct(wb)), 1e-12);
}

TEST(RigidBody, AxisAngleIsEq15) {
  const Vec3 u = Vec3(1, -2, 0.5).normalized();
  const double theta = 1.1;
  EXPECT_LT((axisAngle(u, theta) - Eigen::AngleAxisd(theta, u).toRotationMatrix()).norm(), 1e-14);
}

TEST(RigidBody, TorqueFreeAsymmetricBodyKeepsEnergyAndFollowsEuler) {
  const Vec3 moments(1.0, 2.0, 3.0);
  const Vec3 w0(0.4, 0.1, 1.5);  // close to the stable major axis
  Quat q = Quat(Eigen::AngleAxisd(0.3, Vec3(0, 1, 1).normalized()));
  const Vec3 l = angularMomentum(q, moments, q.toRotationMatrix() * w0);
  const double e0 = rotationalEnergy(q, moments, l);
  Reference ref{moments, w0, q};
  const double dt = 1e-3;
  for (int n = 0; n < 20000; ++n) {
    q = freeRotation(q, moments, l, dt);
    for (int k = 0; k < 100; ++k) ref.step(dt / 100);
    ASSERT_NEAR(rotationalEnergy(q, moments, l) / e0, 1.0, 1e-5) << "step " << n;
  }
  // Angular momentum in the world frame: the reference's must equal the (conserved) initial L.
  const Vec3 lRef = ref.q.toRotationMatrix() * moments.cwiseProduct(ref.wBody);
  EXPECT_LT((lRef - l).norm() / l.norm(), 1e-8);
  // Same orientation after t = 20 (about 5 turns), to the integrator's accuracy.
  EXPECT_LT(q.angularDistance(ref.q), 2e-3);
}

TEST(RigidBody, IntermediateAxisFlips) {
  // Dzhanibekov effect: spin about the intermediate axis with a small perturbation flips the
  // body periodically. The NO_SQUISH body must flip when the reference body flips.
  const Vec3 moments(1.0, 2.0, 3.0);
  const Vec3 w0(1e-3, 2.0, 1e-3);
  Quat q = Quat::Identity();
  const Vec3 l = angularMomentum(q, moments, w0);
  const double e0 = rotationalEnergy(q, moments, l);
  Reference ref{moments, w0, q};
  const double dt = 1e-3;
  double firstFlip = -1.0, firstFlipRef = -1.0;
  for (int n = 1; n <= 20000 && (firstFlip < 0 || firstFlipRef < 0); ++n) {
    q = freeRotation(q, moments, l, dt);
    for (int k = 0; k < 100; ++k) ref.step(dt / 100);
    const Vec3 wBody = q.toRotationMatrix().transpose() * angularVelocity(q, moments, l);
    if (firstFlip < 0 && wBody.y() < 0.0) firstFlip = n * dt;
    if (firstFlipRef < 0 && ref.wBody.y() < 0.0) firstFlipRef = n * dt;
    ASSERT_NEAR(rotationalEnergy(q, moments, l) / e0, 1.0, 1e-5);
  }
  ASSERT_GT(firstFlip, 0.0) << "no flip in t = 20";
  ASSERT_GT(firstFlipRef, 0.0);
  EXPECT_NEAR(firstFlip / firstFlipRef, 1.0, 0.01);
}

TEST(RigidBody, EnergyErrorIsSecondOrderWithoutDrift) {
  const Vec3 moments(0.5, 1.3, 2.2);
  const Vec3 w0(1.0, 0.7, -0.4);
  auto maxError = [&](double dt) {
    Quat q = Quat::Identity();
    const Vec3 l = angularMomentum(q, moments, w0);
    const double e0 = rotationalEnergy(q, moments, l);
    double worst = 0.0;
    for (int n = 0; n < static_cast<int>(50.0 / dt); ++n) {
      q = freeRotation(q, moments, l, dt);
      worst = std::max(worst, std::abs(rotationalEnergy(q, moments, l) / e0 - 1.0));
    }
    return worst;
  };
  const double e1 = maxError(0.02), e2 = maxError(0.01);
  EXPECT_LT(e1, 1e-2);
  EXPECT_NEAR(e1 / e2, 4.0, 1.0);  // halving dt divides the (bounded) error by ~4
}

// The series of sinCos against libm, in units in the last place, over the small angles (both
// signs, down to subnormal-free tiny ones and up to the switch) and beyond the switch.
TEST(RigidBody, SinCosAgreesWithLibmToAnUlp) {
  auto ulps = [](double a, double b) {
    const double scale = std::max(std::abs(b), std::numeric_limits<double>::min());
    return std::abs(a - b) / (scale * std::numeric_limits<double>::epsilon());
  };
  double worstSin = 0.0, worstCos = 0.0;
  for (int k = -20000; k <= 20000; ++k) {
    for (double x : {k * (1.2 * kSmallAngle / 20000.0), k * 1e-12}) {
      double s, c;
      sinCos(x, s, c);
      if (x != 0.0) worstSin = std::max(worstSin, ulps(s, std::sin(x)));
      worstCos = std::max(worstCos, ulps(c, std::cos(x)));
    }
  }
  EXPECT_LE(worstSin, 1.0);
  EXPECT_LE(worstCos, 1.0);
  double s, c;
  sinCos(2.5, s, c);  // beyond the switch: libm itself
  EXPECT_EQ(s, std::sin(2.5));
  EXPECT_EQ(c, std::cos(2.5));
}
