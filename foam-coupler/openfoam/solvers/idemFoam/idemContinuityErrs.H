// idemContinuityErrs.H - continuity errors of eq. 1, ddt(n) + div(phi) = 0
{
    volScalarField contErr(fvc::ddt(voidfraction) + fvc::div(phi));

    const scalar sumLocalContErr =
        runTime.deltaTValue()*mag(contErr)().weightedAverage(mesh.V()).value();

    const scalar globalContErr =
        runTime.deltaTValue()*contErr.weightedAverage(mesh.V()).value();

    cumulativeContErr += globalContErr;

    Info<< "time step continuity errors : sum local = " << sumLocalContErr
        << ", global = " << globalContErr
        << ", cumulative = " << cumulativeContErr
        << endl;
}
