/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "divided.H"
#include "cellLocator.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace idem
{
namespace voidFractionModels
{
    defineTypeNameAndDebug(divided, 0);
    addToRunTimeSelectionTable(voidFractionModel, divided, dictionary);
}
}
}


Foam::idem::voidFractionModels::divided::divided
(
    const dictionary& dict,
    const fvMesh& mesh
)
:
    voidFractionModel(typeName, dict, mesh),
    unitPoints_(coeffs_.lookupOrDefault<label>("samples", 64)),
    radiusFactor_(coeffs_.lookupOrDefault<scalar>("radiusFactor", 1))
{
    const label N = unitPoints_.size();
    if (N < 1 || !(radiusFactor_ > 0))
    {
        FatalIOErrorInFunction(coeffs_)
            << "divided: 'samples' must be >= 1 and 'radiusFactor' > 0; got samples "
            << N << ", radiusFactor " << radiusFactor_ << exit(FatalIOError);
    }
    // Equal-volume shells, Fibonacci-spiral directions (golden angle)
    const scalar golden = constant::mathematical::pi*(3 - Foam::sqrt(5.0));
    forAll(unitPoints_, k)
    {
        const scalar r = Foam::cbrt((k + 0.5)/N);
        const scalar z = 1 - 2*(k + 0.5)/N;
        const scalar rho = Foam::sqrt(max(1 - z*z, scalar(0)));
        const scalar phi = golden*k;
        unitPoints_[k] = r*vector(rho*Foam::cos(phi), rho*Foam::sin(phi), z);
    }
}


void Foam::idem::voidFractionModels::divided::shares
(
    const point& x,
    const scalar d,
    const label centreCell,
    const cellLocator& cells,
    DynamicList<cellWeight>& out
) const
{
    const label start = out.size();
    const scalar w = 1.0/unitPoints_.size();
    const scalar R = 0.5*d*radiusFactor_;
    if (cells.insideCell(x, R, centreCell))
    {
        out.append(cellWeight{centreCell, 1});
        return;
    }

    for (const vector& u : unitPoints_)
    {
        const point p = x + R*u;
        label cell = cells.findCell(p, centreCell);
        if (cell < 0) cell = centreCell;   // outside this processor's cells: keep the volume here
        // merge with an existing share of this particle
        bool merged = false;
        for (label k = start; k < out.size(); ++k)
        {
            if (out[k].cell == cell) { out[k].weight += w; merged = true; break; }
        }
        if (!merged) out.append(cellWeight{cell, w});
    }
}
