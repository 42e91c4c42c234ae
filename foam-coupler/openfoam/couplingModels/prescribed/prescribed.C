/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "prescribed.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace idem
{
namespace couplingModels
{
    defineTypeNameAndDebug(prescribed, 0);
    addToRunTimeSelectionTable(couplingModel, prescribed, dictionary);
}
}
}


namespace
{
Foam::volScalarField readVoidfraction(const Foam::fvMesh& mesh, const Foam::word& name)
{
    using namespace Foam;
    Info<< "    prescribed: reading field " << name << endl;
    return volScalarField
    (
        IOobject
        (
            name,
            mesh.time().timeName(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        ),
        mesh
    );
}
}


Foam::idem::couplingModels::prescribed::prescribed
(
    const dictionary& dict,
    couplingFields& fields
)
:
    couplingModel(typeName, dict, fields),
    nFrom_
    (
        readVoidfraction
        (
            fields.mesh, coeffs_.lookupOrDefault<word>("from", "voidfractionFrom")
        )
    ),
    nTo_
    (
        readVoidfraction
        (
            fields.mesh, coeffs_.lookupOrDefault<word>("to", "voidfractionTo")
        )
    ),
    weight_(Function1<scalar>::New("weight", coeffs_))
{
    const scalar nMin = min(gMin(nFrom_.primitiveField()), gMin(nTo_.primitiveField()));
    const scalar nMax = max(gMax(nFrom_.primitiveField()), gMax(nTo_.primitiveField()));
    if (nMin <= 0 || nMax > 1)
    {
        FatalIOErrorInFunction(coeffs_)
            << "prescribed: fields " << nFrom_.name() << " and " << nTo_.name()
            << " must lie in (0, 1]; found values in [" << nMin << ", " << nMax
            << "]" << exit(FatalIOError);
    }

    // The start time level, so that the first ddt(n) goes from w(t0) to w(t1)
    setVoidfraction();
}


void Foam::idem::couplingModels::prescribed::setVoidfraction()
{
    const scalar w = weight_->value(fields_.mesh.time().value());
    volScalarField& n = fields_.voidfraction;
    n.primitiveFieldRef() = (1 - w)*nFrom_.primitiveField() + w*nTo_.primitiveField();
    n.correctBoundaryConditions();
}


void Foam::idem::couplingModels::prescribed::beforeFluidStep()
{
    setVoidfraction();
}
