// UEqn.H - momentum predictor of eq. 2 (docs/idemFoam.md), for the interstitial U:
//
//   ddt(n U) + div(phi U) - div(n nuEff (grad U + dev2(T(grad U))))
//     + (Ksl/rho) U                                   [implicit part of the exchange]
//  == - n grad p + (Ksl Us + fExplicit)/rho + fvOptions
//
// phi is the superficial flux, so div(phi U) = div(n U U). The stress term is
// pisoFoam's linear-viscous divDevReff with n inside the divergence (eq. 2's div(n tau));
// its scheme names are pisoFoam's, so pisoFoam's fvSchemes serve unchanged.

tmp<fvVectorMatrix> tUEqn
(
    fvm::ddt(voidfraction, U) + fvm::div(phi, U)
  + (
      - fvc::div
        (
            (voidfraction*turbulence->nuEff())*dev2(T(fvc::grad(U))),
            "div((nuEff*dev2(T(grad(U)))))"
        )
      - fvm::laplacian
        (
            voidfraction*turbulence->nuEff(), U, "laplacian(nuEff,U)"
        )
    )
 ==
    fvOptions(U)
);
fvVectorMatrix& UEqn = tUEqn.ref();

if (momentumExchange)
{
    // Particle -> fluid force density F_{p->f} = Ksl (Us - U) + fExplicit, over rho_f
    UEqn += fvm::Sp(Ksl/rho, U);
    UEqn -= (Ksl*Us + fExplicit)/rho;
}

UEqn.relax();

fvOptions.constrain(UEqn);

if (piso.momentumPredictor())
{
    solve(UEqn == -voidfraction*fvc::grad(p));

    fvOptions.correct(U);
}
