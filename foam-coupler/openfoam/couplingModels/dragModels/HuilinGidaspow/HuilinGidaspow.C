/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912
\*---------------------------------------------------------------------------*/

// The core first: plain C++17 + Eigen, no OpenFOAM macro may touch it
#include "idem/fluid/drag.h"

#include "HuilinGidaspow.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace idem
{
namespace dragModels
{
    defineTypeNameAndDebug(HuilinGidaspow, 0);
    addToRunTimeSelectionTable(dragModel, HuilinGidaspow, dictionary);
}
}
}


Foam::scalar Foam::idem::dragModels::HuilinGidaspow::CdRe(const scalar Re, const scalar n) const
{
    return ::idem::fluid::huilinGidaspowCdRe(Re, n);
}
