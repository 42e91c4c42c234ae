/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "none.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace idem
{
namespace couplingModels
{
    defineTypeNameAndDebug(none, 0);
    addToRunTimeSelectionTable(couplingModel, none, dictionary);
}
}
}


Foam::idem::couplingModels::none::none
(
    const dictionary& dict,
    couplingFields& fields
)
:
    couplingModel(typeName, dict, fields)
{}
