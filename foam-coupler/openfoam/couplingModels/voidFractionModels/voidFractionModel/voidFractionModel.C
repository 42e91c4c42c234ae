/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "voidFractionModel.H"

namespace Foam
{
namespace idem
{
    defineTypeNameAndDebug(voidFractionModel, 0);
    defineRunTimeSelectionTable(voidFractionModel, dictionary);
}
}


Foam::idem::voidFractionModel::voidFractionModel
(
    const word& type,
    const dictionary& dict,
    const fvMesh& mesh
)
:
    mesh_(mesh),
    coeffs_(dict.optionalSubDict(type + "Coeffs")),
    minimum_(dict.lookupOrDefault<scalar>("minimum", 0.1)),
    sweeps_(dict.lookupOrDefault<label>("redistributionSweeps", 20))
{
    if (!(minimum_ > 0 && minimum_ < 1))
    {
        FatalIOErrorInFunction(dict)
            << "voidFractionModel: 'minimum' must lie in (0, 1), got " << minimum_
            << exit(FatalIOError);
    }
    if (sweeps_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "voidFractionModel: 'redistributionSweeps' must be >= 0, got " << sweeps_
            << exit(FatalIOError);
    }
}


Foam::autoPtr<Foam::idem::voidFractionModel> Foam::idem::voidFractionModel::New
(
    const dictionary& dict,
    const fvMesh& mesh
)
{
    const word modelType(dict.get<word>("type"));

    Info<< "    void-fraction model " << modelType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "voidFractionModel",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<voidFractionModel>(cstrIter()(dict, mesh));
}


Foam::scalar Foam::idem::voidFractionModel::setVoidfraction
(
    const UList<scalar>& volumes,
    const UList<label>& first,
    const UList<cellWeight>& weights,
    volScalarField& n
) const
{
    const scalarField& V = mesh_.V();
    scalarField solid(mesh_.nCells(), Zero);

    forAll(volumes, i)
    {
        for (label k = first[i]; k < first[i + 1]; ++k)
        {
            solid[weights[k].cell] += weights[k].weight*volumes[i];
        }
    }

    // Lower bound n >= minimum: push the excess to the face neighbours in
    // proportion to their free room (volume conserving while there is room).
    const scalarField room((1 - minimum_)*V);
    const labelListList& cellCells = mesh_.cellCells();

    for (label sweep = 0; sweep < sweeps_; ++sweep)
    {
        bool moved = false;
        forAll(solid, c)
        {
            const scalar excess = solid[c] - room[c];
            if (excess <= 0) continue;

            scalar free = 0;
            for (const label nb : cellCells[c])
            {
                free += max(room[nb] - solid[nb], scalar(0));
            }
            if (free <= 0) continue;

            const scalar give = min(excess, free);
            for (const label nb : cellCells[c])
            {
                const scalar f = max(room[nb] - solid[nb], scalar(0));
                solid[nb] += give*f/free;
            }
            solid[c] -= give;
            moved = true;
        }
        if (!moved) break;
    }

    scalar lost = 0;
    forAll(solid, c)
    {
        if (solid[c] > room[c])
        {
            lost += solid[c] - room[c];
            solid[c] = room[c];
        }
    }

    n.primitiveFieldRef() = 1 - solid/V;
    n.correctBoundaryConditions();

    return lost;
}
