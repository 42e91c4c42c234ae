// pEqn.H - pressure corrector enforcing eq. 1, ddt(n) + div(phi) = 0, with the
// superficial flux phi = n_f (HbyA_f . S_f + ddtCorr) - n_f^2 rAU_f |S_f| snGrad(p)
// (docs/idemFoam.md). From UEqn: A U = H - n grad p  =>  U = HbyA - rAU n grad p.

volScalarField rAU(1.0/UEqn.A());
surfaceScalarField rAUf(fvc::interpolate(rAU));
volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));
surfaceScalarField phiHbyA
(
    "phiHbyA",
    voidfractionf
   *(
        fvc::flux(HbyA)
        // Rhie-Chow time-derivative correction of ddt(n U): phi.oldTime() vs (n0 U0)_f
      + rAUf*fvc::ddtCorr(voidfraction, U, phi)
    )
);

adjustPhi(phiHbyA, U, p);

// Diffusivity of the pressure equation: n_f^2 rAU_f
surfaceScalarField rAUnf2("rAUnf2", sqr(voidfractionf)*rAUf);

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

U = HbyA - rAU*voidfraction*fvc::grad(p);
U.correctBoundaryConditions();
fvOptions.correct(U);
