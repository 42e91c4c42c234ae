// Fluid-particle interaction of the CFD-iDEM coupling, as plain functions of the particle's
// size, its slip velocity and the fluid state at the particle.
//
// Specification: Xiong et al. (the seed paper), sect. 2.3, eqs. 16-20. The force on a particle
// is F = F_D + F_grad p (eq. 16) with
//     F_D      = 1/2 A' C_D rho_f |u_f - v_p| (u_f - v_p) = K (u_f - v_p)      (eq. 17)
//     F_grad p = -V_p grad p                                                    (eq. 20)
// and C_D of Huilin & Gidaspow (eqs. 18-19), a blend of Ergun and Wen & Yu.
//
// Conventions, used by every function here:
//   * Re = rho_f d |u_f - v_p| / mu_f: the INTERSTITIAL slip speed and the particle's
//     equivalent diameter d (the diameter of the sphere of equal volume);
//   * n is the fluid volume fraction (voidage, the paper's alpha_f) at the particle, in (0, 1];
//   * a drag law returns the product C_D Re of its effective drag coefficient (voidage
//     corrections included) and Re: finite at zero slip, so a particle at rest in still fluid
//     has a finite exchange coefficient K and zero force;
//   * the slip velocity w = u_f - v_p; a drag force acts along +w on the particle.
// The expressions keep the operation order of the coupling model they came from
// (couplingModels/iDEM and dragModels, foam-coupler/openfoam), so moving them here changed no
// bit of a coupled run.
#pragma once

#include <Eigen/Core>

namespace idem::fluid {

using Vec3 = Eigen::Vector3d;

/// Particle Reynolds number Re = rho_f d |w| / mu_f (interstitial slip speed |w|).
double reynoldsNumber(double fluidDensity, double diameter, double slipSpeed,
                      double dynamicViscosity);

/// Ergun (1952) through Gidaspow's (1994) dense-bed exchange coefficient, C_D,Ergun of
/// eq. 18 on the sphere area: C_D Re = 4/3 (150 (1 - n)/n + 1.75 Re). A fixed bed of
/// porosity n then carries Ergun's pressure drop (valid for dense beds, n < 0.8).
double ergunCdRe(double Re, double n);

/// Wen & Yu (1966) as used by Gidaspow (1994), C_D,Wen&Yu of eq. 18:
/// C_D = C_D0(n Re) n^-1.65 with Schiller-Naumann's C_D0 = 24/(n Re) (1 + 0.15 (n Re)^0.687)
/// below n Re = 1000 and 0.44 above. At n = 1 it is Schiller-Naumann; at Re -> 0, Stokes.
double wenYuCdRe(double Re, double n);

/// Di Felice (1994): Dallavalle's C_D0 = (0.63 + 4.8/sqrt(Re_s))^2 at Re_s = n Re times the
/// voidage function n^-chi, chi = 3.7 - 0.65 exp(-(1.5 - log10 Re_s)^2/2), on the
/// superficial slip: C_D = C_D0(n Re) n^(2 - chi).
double diFeliceCdRe(double Re, double n);

/// The switch of Huilin & Gidaspow (2003), eq. 19: psi = 1/2 + arctan(150 x 1.75 (0.8 - n))/pi;
/// 1/2 at n = 0.8, towards 1 (Ergun) in dense beds and 0 (Wen & Yu) in dilute ones.
double huilinGidaspowSwitch(double n);

/// Huilin & Gidaspow (2003), eq. 18: C_D = psi C_D,Ergun + (1 - psi) C_D,Wen&Yu, psi of
/// eq. 19. Continuous in n, unlike Gidaspow's (1994) jump at n = 0.8.
double huilinGidaspowCdRe(double Re, double n);

/// Area pi d^2/4 of the equivalent sphere, the drag area when the shape is not resolved.
double sphereArea(double diameter);

/// Momentum-exchange coefficient of eq. 17 [kg/s]: K = 1/2 A mu_f (C_D Re)/d, so that
/// F_D = K w; A is the projected area A' normal to w (shape::projectedArea) or sphereArea(d).
double exchangeCoefficient(double area, double dynamicViscosity, double CdRe, double diameter);

/// Drag force of eq. 17, F_D = K w, for the slip velocity w = u_f - v_p.
Vec3 dragForce(double exchangeCoefficient, const Vec3& slipVelocity);

/// Pressure-gradient force of eq. 20, F = -V_p grad p, with the kinematic pressure p/rho_f of
/// an incompressible solver: F = -(V_p rho_f) grad(p/rho_f).
Vec3 pressureGradientForce(double volume, double fluidDensity,
                           const Vec3& kinematicPressureGradient);

/// Buoyancy of the hydrostatic part that the solver's pressure excludes: F = -rho_f V_p g.
/// Not a term of the paper (eq. 16); for scenes whose p is the dynamic pressure only.
Vec3 buoyancyForce(double volume, double fluidDensity, const Vec3& gravity);

/// Viscous-stress force V_p div(tau) = rho_f V_p nu_f lap(u_f). Not a term of the paper.
Vec3 viscousForce(double volume, double fluidDensity, double kinematicViscosity,
                  const Vec3& velocityLaplacian);

}  // namespace idem::fluid
