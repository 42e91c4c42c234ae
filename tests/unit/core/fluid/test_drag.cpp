// Drag laws, exchange coefficient and fluid forces (idem/fluid/drag.h): hand-computed values,
// the Stokes and Schiller-Naumann limits, Ergun's pressure drop of a fixed bed, the
// Huilin-Gidaspow switch (eqs. 18-19) and its continuity, Wen-Yu's branch at n Re = 1000.
#include <gtest/gtest.h>

#include <cmath>

#include "idem/constants.h"
#include "idem/fluid/drag.h"

namespace idem::fluid {
namespace {

constexpr double kRho = 1000.0;  // water [kg/m^3]
constexpr double kMu = 1e-3;     // [Pa s]

// Hand values (a calculator, from the formulas in drag.h):
//   Ergun, Re 10, n 0.4: 4/3 (150 0.6/0.4 + 17.5) = 4/3 242.5 = 323.333...
//   Wen-Yu, Re 10, n 0.5: 24/0.5 (1 + 0.15 5^0.687) 0.5^-1.65 = 218.909278977...
//   Di Felice, Re 100, n 1: (0.63 10 + 4.8)^2 = 123.21
//   Di Felice, Re 20, n 0.6: Re_s 12, chi = 3.7 - 0.65 exp(-(1.5 - log10 12)^2/2),
//     (0.63 sqrt 12 + 4.8)^2/0.6 0.6^(2 - chi) = 142.894879760...
//   psi(0.7) = 1/2 + arctan(26.25)/pi = 0.98787976998...
TEST(DragLaws, HandComputedValues) {
  EXPECT_NEAR(ergunCdRe(10, 0.4), 323.3333333333333, 1e-12);
  EXPECT_NEAR(wenYuCdRe(10, 0.5), 218.90927897788958, 1e-11);
  EXPECT_NEAR(diFeliceCdRe(100, 1.0), 123.21, 1e-12);
  EXPECT_NEAR(diFeliceCdRe(20, 0.6), 142.89487976038845, 1e-11);
  EXPECT_NEAR(huilinGidaspowSwitch(0.7), 0.9878797699802696, 1e-15);
  EXPECT_NEAR(huilinGidaspowCdRe(10, 0.7), 108.90192272143896, 1e-11);
  EXPECT_NEAR(huilinGidaspowCdRe(10, 0.9), 53.17045259095671, 1e-11);
}

TEST(DragLaws, StokesLimitOfASingleSphere) {
  // n = 1, Re -> 0: C_D Re -> 24 (Wen-Yu = Schiller-Naumann), so K = 3 pi mu d (Stokes).
  const double d = 1e-4;
  const double K = exchangeCoefficient(sphereArea(d), kMu, wenYuCdRe(0.0, 1.0), d);
  EXPECT_NEAR(K, 3 * kPi * kMu * d, 1e-15 * K);
  // Dallavalle's limit in Di Felice: 4.8^2 = 23.04 (4 % below Stokes)
  EXPECT_NEAR(diFeliceCdRe(0.0, 1.0), 23.04, 1e-12);
  // finite at zero slip: a particle at rest in still fluid has a finite K and no force
  for (double n : {0.3, 0.6, 0.9, 1.0}) {
    EXPECT_TRUE(std::isfinite(ergunCdRe(0.0, n)));
    EXPECT_TRUE(std::isfinite(wenYuCdRe(0.0, n)));
    EXPECT_TRUE(std::isfinite(diFeliceCdRe(0.0, n)));
    EXPECT_TRUE(std::isfinite(huilinGidaspowCdRe(0.0, n)));
  }
  EXPECT_EQ(dragForce(2.5, Vec3::Zero()), Vec3::Zero());
}

TEST(DragLaws, WenYuIsSchillerNaumannInClearFluid) {
  for (double Re : {0.1, 1.0, 10.0, 100.0, 999.0})
    EXPECT_NEAR(wenYuCdRe(Re, 1.0), 24 * (1 + 0.15 * std::pow(Re, 0.687)), 1e-12 * Re * 24);
  EXPECT_DOUBLE_EQ(wenYuCdRe(2000, 1.0), 0.44 * 2000);
  // the Newton branch joins Schiller-Naumann within 0.4 % at n Re = 1000
  const double below = wenYuCdRe(1000 * (1 - 1e-12), 1.0), above = wenYuCdRe(1000, 1.0);
  EXPECT_NEAR(below, above, 0.004 * above);
  // Stokes regime: C_D Re = 24/n n^-1.65, i.e. n^-2.65 times the single sphere's
  EXPECT_NEAR(wenYuCdRe(0.0, 0.5) / wenYuCdRe(0.0, 1.0), std::pow(0.5, -2.65), 1e-12);
}

TEST(DragLaws, ErgunGivesErgunsPressureDropOfAFixedBed) {
  // Spheres of d at porosity n, superficial velocity U (interstitial U/n): the drag per bed
  // volume, (1 - n)/V_p K (U/n), balances n dP/dz (the fluid carries -n grad p, eq. 2), so
  // (drag per volume)/n is Ergun's 150 (1-n)^2 mu U/(n^3 d^2) + 1.75 (1-n) rho U^2/(n^3 d).
  const double d = 3e-3;
  for (double n : {0.36, 0.4776, 0.6}) {
    for (double U : {1e-3, 1e-2, 5e-2}) {
      const double w = U / n;
      const double Re = reynoldsNumber(kRho, d, w, kMu);
      const double K = exchangeCoefficient(sphereArea(d), kMu, ergunCdRe(Re, n), d);
      const double perVolume = (1 - n) / (kPi * d * d * d / 6) * K * w;
      const double ergun = 150 * (1 - n) * (1 - n) * kMu * U / (n * n * n * d * d) +
                           1.75 * (1 - n) * kRho * U * U / (n * n * n * d);
      EXPECT_NEAR(perVolume / n, ergun, 1e-12 * ergun) << "n " << n << " U " << U;
    }
  }
}

TEST(DragLaws, HuilinGidaspowSwitchAndLimits) {
  // eq. 19: psi = 1/2 exactly at n = 0.8, the mean of the two laws there (eq. 18)
  EXPECT_DOUBLE_EQ(huilinGidaspowSwitch(0.8), 0.5);
  for (double Re : {0.0, 1.0, 50.0, 500.0})
    EXPECT_NEAR(huilinGidaspowCdRe(Re, 0.8), 0.5 * (ergunCdRe(Re, 0.8) + wenYuCdRe(Re, 0.8)),
                1e-12 * ergunCdRe(Re, 0.8));
  // continuous through the switch, unlike Gidaspow's (1994) jump: the change over 2e-9 in n
  // is that of a smooth function (slope ~ 262.5/pi times the laws' difference)
  for (double Re : {1.0, 50.0}) {
    const double lo = huilinGidaspowCdRe(Re, 0.8 - 1e-9), hi = huilinGidaspowCdRe(Re, 0.8 + 1e-9);
    const double jump = std::abs(ergunCdRe(Re, 0.8) - wenYuCdRe(Re, 0.8));
    EXPECT_GT(jump, 1.0);
    EXPECT_LT(std::abs(hi - lo), 1e-6 * jump);
  }
  // dense: Ergun (psi -> 1); dilute: Wen-Yu (psi -> 0)
  EXPECT_NEAR(huilinGidaspowCdRe(10, 0.4), ergunCdRe(10, 0.4), 0.01 * ergunCdRe(10, 0.4));
  EXPECT_NEAR(huilinGidaspowCdRe(10, 0.99), wenYuCdRe(10, 0.99), 0.02 * wenYuCdRe(10, 0.99));
  for (double n = 0.3; n <= 1.0; n += 0.05) {
    EXPECT_GT(huilinGidaspowSwitch(n), 0.0);
    EXPECT_LT(huilinGidaspowSwitch(n), 1.0);
    EXPECT_LE(huilinGidaspowSwitch(n + 0.01), huilinGidaspowSwitch(n));
  }
}

TEST(FluidForces, ExchangeCoefficientAndForcesOfEqs17And20) {
  // eq. 17 on a given area: K = 1/2 A mu C_D Re / d, F_D = K w
  const double A = 2e-6, d = 1.5e-3, CdRe = 40.0;
  const double K = exchangeCoefficient(A, kMu, CdRe, d);
  EXPECT_NEAR(K, 0.5 * 2e-6 * 1e-3 * 40.0 / 1.5e-3, 1e-20);
  const Vec3 w(0.01, -0.02, 0.03);
  EXPECT_TRUE(dragForce(K, w).isApprox(K * w, 1e-15));
  // it is 1/2 A C_D rho |w| w with C_D = (C_D Re)/Re
  const double Re = reynoldsNumber(kRho, d, w.norm(), kMu);
  EXPECT_TRUE(dragForce(K, w).isApprox(0.5 * A * (CdRe / Re) * kRho * w.norm() * w, 1e-12));
  EXPECT_NEAR(sphereArea(2.0), kPi, 1e-15);
  // eq. 20 with the kinematic pressure p/rho: F = -V_p rho grad(p/rho)
  const double Vp = kPi / 6 * d * d * d;
  const Vec3 gradp(0.0, 0.0, -9.81);  // hydrostatic: an upward force rho V_p g
  EXPECT_TRUE(pressureGradientForce(Vp, kRho, gradp).isApprox(Vec3(0, 0, kRho * Vp * 9.81), 1e-15));
  EXPECT_TRUE(
      buoyancyForce(Vp, kRho, Vec3(0, 0, -9.81)).isApprox(Vec3(0, 0, kRho * Vp * 9.81), 1e-15));
  EXPECT_TRUE(viscousForce(Vp, kRho, 1e-6, Vec3(1, 2, 3))
                  .isApprox(Vp * kRho * 1e-6 * Vec3(1, 2, 3), 1e-15));
}

}  // namespace
}  // namespace idem::fluid
