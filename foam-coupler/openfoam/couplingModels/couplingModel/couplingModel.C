/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "couplingModel.H"

namespace Foam
{
namespace idem
{
    defineTypeNameAndDebug(couplingModel, 0);
    defineRunTimeSelectionTable(couplingModel, dictionary);
}
}


Foam::idem::couplingModel::couplingModel
(
    const word& type,
    const dictionary& dict,
    couplingFields& fields
)
:
    dict_(dict),
    coeffs_(dict.optionalSubDict(type + "Coeffs")),
    fields_(fields)
{}
