/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912
\*---------------------------------------------------------------------------*/

// The core first: plain C++17 + Eigen, no OpenFOAM macro may touch it
#include "idem/fluid/drag.h"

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


Foam::scalar Foam::idem::dragModels::Ergun::CdRe(const scalar Re, const scalar n) const
{
    return ::idem::fluid::ergunCdRe(Re, n);
}
