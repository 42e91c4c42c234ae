#include "idem/fluid/drag.h"

#include <cmath>

#include "idem/constants.h"

namespace idem::fluid {

namespace {
// Floor of Re_s under the logarithm of Di Felice's chi (the value of OpenFOAM's SMALL, so that
// idemFoam's results do not depend on where the law lives): chi is that of Re_s = 1e-15 when
// the slip vanishes.
constexpr double kSmallReynolds = 1.0e-15;
}  // namespace

double reynoldsNumber(double fluidDensity, double diameter, double slipSpeed,
                      double dynamicViscosity) {
  return fluidDensity * diameter * slipSpeed / dynamicViscosity;
}

double ergunCdRe(double Re, double n) {
  constexpr double viscous = 150.0;  // Ergun's viscous constant
  constexpr double inertial = 1.75;  // Ergun's inertial constant
  return (4.0 / 3.0) * (viscous * (1 - n) / n + inertial * Re);
}

double wenYuCdRe(double Re, double n) {
  const double nRe = n * Re;
  const double Cd0Re = nRe < 1000 ? 24.0 / n * (1 + 0.15 * std::pow(nRe, 0.687)) : 0.44 * Re;
  return Cd0Re * std::pow(n, -1.65);
}

double diFeliceCdRe(double Re, double n) {
  const double Res = n * Re;
  const double root = std::sqrt(Res);
  const double a = 0.63 * root + 4.8;
  const double Cd0Res = a * a;  // C_D0 Re_s, finite at Re_s = 0
  const double lg = std::log10(Res > kSmallReynolds ? Res : kSmallReynolds);
  const double b = 1.5 - lg;
  const double chi = 3.7 - 0.65 * std::exp(-0.5 * (b * b));
  return Cd0Res / n * std::pow(n, 2 - chi);
}

double huilinGidaspowSwitch(double n) {
  return 0.5 + std::atan(150.0 * 1.75 * (0.8 - n)) / kPi;  // eq. 19
}

double huilinGidaspowCdRe(double Re, double n) {
  const double psi = huilinGidaspowSwitch(n);
  return psi * ergunCdRe(Re, n) + (1 - psi) * wenYuCdRe(Re, n);  // eq. 18
}

double sphereArea(double diameter) { return 0.25 * kPi * diameter * diameter; }

double exchangeCoefficient(double area, double dynamicViscosity, double CdRe, double diameter) {
  return 0.5 * area * dynamicViscosity * CdRe / diameter;  // eq. 17
}

Vec3 dragForce(double exchangeCoefficient, const Vec3& slipVelocity) {
  return exchangeCoefficient * slipVelocity;  // eq. 17
}

Vec3 pressureGradientForce(double volume, double fluidDensity,
                           const Vec3& kinematicPressureGradient) {
  return -(volume * fluidDensity) * kinematicPressureGradient;  // eq. 20
}

Vec3 buoyancyForce(double volume, double fluidDensity, const Vec3& gravity) {
  return -(volume * fluidDensity) * gravity;
}

Vec3 viscousForce(double volume, double fluidDensity, double kinematicViscosity,
                  const Vec3& velocityLaplacian) {
  return (volume * fluidDensity * kinematicViscosity) * velocityLaplacian;
}

}  // namespace idem::fluid
