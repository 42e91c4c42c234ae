/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912

Application
    idemFoam

Description
    Transient solver of the locally averaged incompressible Navier-Stokes
    equations of the CFD-iDEM coupling (seed paper, sect. 2.1, eqs. 1-2), with
    the PISO algorithm (the structure of OpenFOAM v1912's pisoFoam):

        ddt(n) + div(phi) = 0                                          (eq. 1)

        ddt(n U) + div(phi U) - div(n nuEff (grad U + dev2(T(grad U))))
          = - n grad p + Ksl (Us - U)/rho + fExplicit/rho               (eq. 2)

    where
        n          voidfraction (porosity) [-]
        U          interstitial fluid velocity [m/s]
        phi        superficial face flux (n U)_f . S_f [m^3/s]
        p          kinematic pressure p/rho_f, hydrostatic part excluded [m^2/s^2]
        nuEff      laminar + turbulent viscosity (incompressible::turbulenceModel)
        Ksl, Us    implicit exchange coefficient [kg/m^3/s] and particle velocity
        fExplicit  explicit force density of the particles on the fluid [N/m^3]

    n, Ksl, Us, fExplicit are filled by the coupling model selected in
    constant/couplingProperties (default none: what 0/ gives, n = 1 if absent).
    With n = 1 and no exchange the solver is pisoFoam. See docs/idemFoam.md.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "singlePhaseTransportModel.H"
#include "turbulentTransportModel.H"
#include "pisoControl.H"
#include "fvOptions.H"
#include "couplingModel.H"
#include "checkpointWriter.H"
#include "resumedTime.H"
#include "IFstream.H"

#include <cstdlib>
#include <cstring>

// idem/exchange/mpi_world.h (not included: its namespace idem would be ambiguous beside
// Foam::idem under `using namespace Foam`)
extern "C" void idem_mpi_world_initialise_if_launched(int parallel);

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{
//- A void fraction outside (0, 1] makes eqs. 1-2 meaningless: stop, naming the range.
void checkVoidfraction(const Foam::volScalarField& n)
{
    using namespace Foam;
    const scalar nMin = gMin(n.primitiveField());
    const scalar nMax = gMax(n.primitiveField());
    if (!(nMin > 0) || nMax > 1 + 1e-12)
    {
        FatalErrorInFunction
            << "voidfraction must lie in (0, 1]; at time " << n.time().timeName()
            << " it spans [" << nMin << ", " << nMax << "]" << exit(FatalError);
    }
}
}


int main(int argc, char *argv[])
{
    // In an MPMD coupled job (transport mpi) MPI must start, and the world be split between
    // the two programs, before anything else; with -parallel Pstream starts it.
    bool parallel = false;
    for (int i = 1; i < argc; ++i) parallel = parallel || std::strcmp(argv[i], "-parallel") == 0;
    idem_mpi_world_initialise_if_launched(parallel);

    argList::addNote
    (
        "Transient solver of the locally averaged incompressible Navier-Stokes"
        " equations (CFD-iDEM coupling), using the PISO algorithm."
    );

    argList::addOption
    (
        "startTime",
        "time",
        "Start from this time directory instead of controlDict's startFrom/startTime"
        " (idem-run --resume: the checkpoint's time)"
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createIdemTime.H"
    #include "createMesh.H"
    #include "createControl.H"
    #include "createFields.H"
    #include "initContinuityErrs.H"

    const idem::checkpointWriter checkpoint(mesh);

    turbulence->validate();

    // * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.loop())
    {
        Info<< "Time = " << runTime.timeName() << nl << endl;

        // ==== iDEM coupling hook 1 (particles -> fluid) =====================
        // The coupling model sets voidfraction, Ksl, Us, fExplicit for the
        // new time level (for a DEM run: after the DEM side has advanced to it).
        coupling->beforeFluidStep();
        checkVoidfraction(voidfraction);
        voidfractionf = fvc::interpolate(voidfraction);
        // =====================================================================

        #include "idemCourantNo.H"

        // Pressure-velocity PISO corrector
        {
            #include "UEqn.H"

            // --- PISO loop
            while (piso.correct())
            {
                #include "pEqn.H"
            }
        }

        laminarTransport.correct();
        turbulence->correct();

        // ==== iDEM coupling hook 2 (fluid -> particles) =====================
        // The coupling model computes the fluid forces on the particles
        // (eqs. 16-20) from the new U, p, voidfraction and sends them.
        coupling->afterFluidStep();
        // =====================================================================

        runTime.write();
        checkpoint.write(coupling());

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
