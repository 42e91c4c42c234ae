/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "centre.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace idem
{
namespace voidFractionModels
{
    defineTypeNameAndDebug(centre, 0);
    addToRunTimeSelectionTable(voidFractionModel, centre, dictionary);
}
}
}
