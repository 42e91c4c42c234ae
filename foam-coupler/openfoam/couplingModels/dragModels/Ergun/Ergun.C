/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "Ergun.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace idem
{
namespace dragModels
{
    defineTypeNameAndDebug(Ergun, 0);
    addToRunTimeSelectionTable(dragModel, Ergun, dictionary);
}
}
}


Foam::scalar Foam::idem::dragModels::Ergun::law(const scalar Re, const scalar n)
{
    // C_D Re = 4/3 (150 (1-n)/n + 1.75 Re)    (Gidaspow 1994, dense branch)
    constexpr scalar viscous = 150.0;
    constexpr scalar inertial = 1.75;
    return (4.0/3.0)*(viscous*(1 - n)/n + inertial*Re);
}
