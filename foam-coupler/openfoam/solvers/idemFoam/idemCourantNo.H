// idemCourantNo.H - Courant number of the interstitial velocity, |phi|/n_f
scalar CoNum = 0.0;
scalar meanCoNum = 0.0;
{
    scalarField sumPhi
    (
        fvc::surfaceSum(mag(phi)/voidfractionf)().primitiveField()
    );

    CoNum = 0.5*gMax(sumPhi/mesh.V().field())*runTime.deltaTValue();

    meanCoNum =
        0.5*(gSum(sumPhi)/gSum(mesh.V().field()))*runTime.deltaTValue();
}

Info<< "Courant Number mean: " << meanCoNum
    << " max: " << CoNum << endl;
