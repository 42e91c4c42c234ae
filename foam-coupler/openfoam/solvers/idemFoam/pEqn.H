// pEqn.H - pressure corrector enforcing eq. 1, ddt(n) + div(phi) = 0, with the
// superficial flux phi = n_f (HbyA_f . S_f + ddtCorr) - n_f^2 rAU_f |S_f| snGrad(p)
// (docs/idemFoam.md). From UEqn: A U = H - n grad p  =>  U = HbyA - rAU n grad p.

volScalarField rAU(1.0/UEqn.A());
surfaceScalarField rAUf(fvc::interpolate(rAU));
volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));
// The superficial velocity n HbyA is what is continuous across a step of n (the interstitial
// HbyA jumps there): interpolate the product, not n_f times the interpolated HbyA, which gave
// an odd-even pressure and cell velocities off by up to 48 % next to a step
// (tests/integration/idemfoam_voidfraction_step).
surfaceScalarField phiHbyA
(
    "phiHbyA",
    fvc::flux(voidfraction*HbyA)
    // Rhie-Chow time-derivative correction of ddt(n U): phi.oldTime() vs (n0 U0)_f
  + voidfractionf*rAUf*fvc::ddtCorr(voidfraction, U, phi)
);

adjustPhi(phiHbyA, U, p);

// Diffusivity of the pressure equation, (n^2 rAU)_f: n U = n HbyA - n^2 rAU grad p
surfaceScalarField rAUnf2("rAUnf2", fvc::interpolate(sqr(voidfraction)*rAU));

// Update the pressure BCs to ensure flux consistency (phi_b = n_b U_b . S_f)
constrainPressure(p, voidfraction, U, phiHbyA, rAUnf2);

// Non-orthogonal pressure corrector loop
while (piso.correctNonOrthogonal())
{
    // eq. 1: div(phi) = - ddt(n)
    fvScalarMatrix pEqn
    (
        fvm::laplacian(rAUnf2, p, "laplacian((1|A(U)),p)")
     ==
        fvc::div(phiHbyA) + fvc::ddt(voidfraction)
    );

    pEqn.setReference(pRefCell, pRefValue);

    pEqn.solve(mesh.solver(p.select(piso.finalInnerIter())));

    if (piso.finalNonOrthogonalIter())
    {
        phi = phiHbyA - pEqn.flux();
    }
}

#include "idemContinuityErrs.H"

// Cell velocity (createFields.H, cellVelocity): from the corrected fluxes, or pisoFoam's
// U = HbyA - rAU n grad p.
if (cellVelocityFromFlux)
{
    U = fvc::reconstruct(phi)/voidfraction;
}
else
{
    U = HbyA - rAU*voidfraction*fvc::grad(p);
}
U.correctBoundaryConditions();
fvOptions.correct(U);
