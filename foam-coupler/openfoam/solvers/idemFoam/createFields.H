// createFields.H - the fields of idemFoam (docs/idemFoam.md)

Info<< "Reading field p (kinematic pressure p/rho_f)\n" << endl;
volScalarField p
(
    IOobject
    (
        "p",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

Info<< "Reading field U (interstitial velocity)\n" << endl;
volVectorField U
(
    IOobject
    (
        "U",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);


// --- The exchange fields the coupling fills (eqs. 1-2). All optional in 0/.

// Is field 'name' given in the start time directory?
auto fieldGiven = [&](const word& name, const word& className)
{
    IOobject io(name, runTime.timeName(), mesh, IOobject::MUST_READ);
    const bool found = io.typeHeaderOk<regIOobject>(false);
    if (found && io.headerClassName() != className)
    {
        FatalErrorInFunction
            << "Field " << name << " in " << runTime.timeName()
            << " is a " << io.headerClassName() << ", expected a " << className
            << exit(FatalError);
    }
    return found;
};

const bool voidfractionGiven = fieldGiven("voidfraction", volScalarField::typeName);
Info<< "Reading field voidfraction (porosity n)"
    << (voidfractionGiven ? "" : ": not in 0/, using uniform 1 (zeroGradient)")
    << nl << endl;
volScalarField voidfraction
(
    IOobject
    (
        "voidfraction",
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::AUTO_WRITE
    ),
    mesh,
    dimensionedScalar("voidfraction", dimless, 1),
    zeroGradientFvPatchScalarField::typeName
);
voidfraction.oldTime();     // keep the old time level: ddt(n) in eqs. 1-2

// Void fraction on the faces: enters the superficial flux phi = n_f (U_f . S_f)
surfaceScalarField voidfractionf("voidfractionf", fvc::interpolate(voidfraction));

const bool KslGiven = fieldGiven("Ksl", volScalarField::typeName);
volScalarField Ksl
(
    IOobject
    (
        "Ksl",
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        KslGiven ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
    ),
    mesh,
    dimensionedScalar("Ksl", dimDensity/dimTime, 0),
    zeroGradientFvPatchScalarField::typeName
);

const bool UsGiven = fieldGiven("Us", volVectorField::typeName);
volVectorField Us
(
    IOobject
    (
        "Us",
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        UsGiven ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
    ),
    mesh,
    dimensionedVector("Us", dimVelocity, Zero),
    zeroGradientFvPatchVectorField::typeName
);

const bool fExplicitGiven = fieldGiven("fExplicit", volVectorField::typeName);
volVectorField fExplicit
(
    IOobject
    (
        "fExplicit",
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        fExplicitGiven ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
    ),
    mesh,
    dimensionedVector("fExplicit", dimForce/dimVolume, Zero),
    zeroGradientFvPatchVectorField::typeName
);


// --- Superficial flux phi = n_f (U_f . S_f): the flux of eq. 1
Info<< "Reading/calculating face flux field phi (superficial)\n" << endl;
const bool phiGiven = fieldGiven("phi", surfaceScalarField::typeName);
surfaceScalarField phi
(
    IOobject
    (
        "phi",
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::AUTO_WRITE
    ),
    voidfractionf*fvc::flux(U)
);


label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, piso.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p.name());


singlePhaseTransportModel laminarTransport(U, phi);

autoPtr<incompressible::turbulenceModel> turbulence
(
    incompressible::turbulenceModel::New(U, phi, laminarTransport)
);

#include "createFvOptions.H"


// --- The coupling hook: constant/couplingProperties (default: type none)
IOobject couplingPropertiesIO
(
    "couplingProperties",
    runTime.constant(),
    mesh,
    IOobject::READ_IF_PRESENT,
    IOobject::NO_WRITE
);
const bool couplingPropertiesGiven =
    couplingPropertiesIO.typeHeaderOk<IOdictionary>(true);
IOdictionary couplingProperties(couplingPropertiesIO);
if (!couplingPropertiesGiven)
{
    Info<< "No constant/couplingProperties: coupling model none" << nl << endl;
    couplingProperties.add("type", word("none"));
}
const word couplingType(couplingProperties.get<word>("type"));

// rho_f converts the exchange terms (force densities) to kinematic units:
// needed as soon as they may be non-zero.
const bool exchangeFieldsGiven = KslGiven || UsGiven || fExplicitGiven;
dimensionedScalar rho("rho", dimDensity, 1.0);
if (couplingType != "none" || exchangeFieldsGiven)
{
    rho = dimensionedScalar("rho", dimDensity, laminarTransport);
    Info<< "Fluid density rho = " << rho.value() << nl << endl;
}

idem::couplingFields couplingFields
{
    mesh, voidfraction, Ksl, Us, fExplicit, U, p, phi, rho
};

autoPtr<idem::couplingModel> coupling
(
    idem::couplingModel::New(couplingProperties, couplingFields)
);

// Terms of eq. 2 with Ksl, Us, fExplicit only when something can make them non-zero
const bool momentumExchange = coupling->exchangesMomentum() || exchangeFieldsGiven;
Info<< "Momentum exchange terms in eq. 2: " << (momentumExchange ? "on" : "off")
    << nl << endl;

// Cell velocity after the pressure correction, PISO { cellVelocity flux | momentum; }:
//   flux      U = reconstruct(phi)/n, the velocity that the corrected superficial fluxes carry:
//             continuity holds in every cell, also across a step of n, where pisoFoam's form
//             keeps an odd-even mode in U and p (tests/integration/idemfoam_voidfraction_step);
//   momentum  U = HbyA - rAU n grad p, pisoFoam's form (byte for byte pisoFoam with n = 1).
// Default momentum: flux diverged within 20 steps on the O-grid of cases/suffusion (not yet
// understood, docs/idemFoam.md), so it is an option for regular meshes only.
const word cellVelocity(piso.dict().lookupOrDefault<word>("cellVelocity", "momentum"));
if (cellVelocity != "flux" && cellVelocity != "momentum")
{
    FatalIOErrorInFunction(piso.dict())
        << "cellVelocity " << cellVelocity << " is not known; accepted: flux, momentum"
        << exit(FatalIOError);
}
const bool cellVelocityFromFlux = (cellVelocity == "flux");
Info<< "Cell velocity after the pressure correction: " << cellVelocity << nl << endl;

// The coupling may have set n for the start time: make the face values and
// the flux consistent with it.
checkVoidfraction(voidfraction);
voidfractionf = fvc::interpolate(voidfraction);
if (!phiGiven)
{
    phi = voidfractionf*fvc::flux(U);
}
